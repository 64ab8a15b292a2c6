// A hull as a list of stations: at each longitudinal position x the port half of the section as
// ordered points from the keel up to the deck. Hull axes (the file's): x forward from the file's
// origin, y half-breadth (>= 0, to port), z up from the baseline (keel), metres.
#pragma once

#include <string>
#include <vector>

namespace seakeep::hullgen {

struct OffsetPoint {
  double y = 0.0;  // half-breadth [m]
  double z = 0.0;  // height above the baseline [m]
  bool chine = false;  // a knuckle of the section (native offsets format); kept by readers and writers
};

struct Station {
  double x = 0.0;                   // [m]
  std::vector<OffsetPoint> points;  // keel (y = 0 or a flat keel) to deck, z non-decreasing
};

struct Hull {
  std::string name;
  std::vector<Station> stations;  // strictly increasing x
  // 0 for a monohull. > 0: the stations describe one demihull of a catamaran / SES pair, two
  // identical demihulls (each symmetric about its own centreplane) whose centreplanes lie at
  // y = +-separation/2. Hydrostatics count both; sections and strip theory see one demihull.
  double demihull_separation = 0.0;  // [m]

  double x_aft() const { return stations.front().x; }
  double x_fore() const { return stations.back().x; }
  double depth() const;  // highest z of any point (the deck)
};

// Checks the rules every hull obeys and throws InputError naming `source` and, where given, the
// line of the offending point (lines[i][j] for station i, point j): at least 2 stations with
// increasing x; each station at least 2 points, finite values, y >= 0, z >= 0 and non-decreasing
// from keel to deck.
void check_hull(const Hull& hull, const std::string& source,
                const std::vector<std::vector<long>>& lines = {});

}  // namespace seakeep::hullgen
