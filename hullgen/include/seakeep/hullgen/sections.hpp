// Sections of a hull at a floating position: each station clipped at its local waterline and
// given in section axes (y half-breadth to port, z up from the local waterline, z <= 0), from the
// keel on the centreline to the waterline, ready for the strip/ Frank solver.
#pragma once

#include <vector>

#include "seakeep/hullgen/hull.hpp"

namespace seakeep::hullgen {

// Draft at x_ref and trim (positive bow down): the waterline height above the baseline at x is
// draft + (x - x_ref) tan(trim).
struct FloatingPosition {
  double draft = 0.0;  // [m]
  double trim = 0.0;   // [rad], positive bow down
  double x_ref = 0.0;  // [m]

  double waterline_z(double x) const;
  void validate() const;
};

struct HalfSection {
  double x = 0.0;
  double waterline_z = 0.0;         // local waterline above the baseline [m]
  std::vector<OffsetPoint> points;  // section axes, keel (y = 0) to waterline (z = 0); empty if dry
  double half_breadth = 0.0;        // at the waterline
  double area = 0.0;                // full immersed area [m^2]
  double area_moment_z = 0.0;       // integral of z dA, z from the local waterline [m^3]

  bool immersed() const { return area > 0.0; }
};

// Throws InputError when the waterline lies above the deck of an immersed station ("draft above
// the deck") or no station reaches the waterline.
std::vector<HalfSection> cut_sections(const Hull& hull, const FloatingPosition& position);

// The station clipped at height `waterline_z` above the baseline (the building block of the above).
HalfSection cut_station(const Station& station, double waterline_z);

// `count` stations from x_aft to x_fore, the spacing refined towards both ends (cosine blend), the
// offsets linearly interpolated between the hull's stations at common heights.
Hull resample_stations(const Hull& hull, int count);

}  // namespace seakeep::hullgen
