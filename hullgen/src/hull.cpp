#include "seakeep/hullgen/hull.hpp"

#include <algorithm>
#include <cmath>

#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::hullgen {

using core::InputError;
using core::check::number;

double Hull::depth() const {
  double top = 0.0;
  for (const auto& s : stations)
    for (const auto& p : s.points) top = std::max(top, p.z);
  return top;
}

void check_hull(const Hull& hull, const std::string& source, const std::vector<std::vector<long>>& lines) {
  auto where = [&](std::size_t i, std::size_t j) {
    return core::file_line(source, i < lines.size() && j < lines[i].size() ? lines[i][j] : 0);
  };
  if (!std::isfinite(hull.demihull_separation) || hull.demihull_separation < 0.0)
    throw InputError(source, "separation", "value " + number(hull.demihull_separation) + " must be >= 0");
  if (hull.stations.size() < 2)
    throw InputError(source, "x", "a hull needs at least 2 stations, got " + std::to_string(hull.stations.size()));
  for (std::size_t i = 0; i < hull.stations.size(); ++i) {
    const Station& s = hull.stations[i];
    if (s.points.size() < 2)
      throw InputError(where(i, 0), "x", "station x = " + number(s.x) + " has fewer than 2 points");
    if (!std::isfinite(s.x)) throw InputError(where(i, 0), "x", "not a finite number");
    if (i > 0 && !(s.x > hull.stations[i - 1].x))
      throw InputError(where(i, 0), "x",
                       "value " + number(s.x) + " does not increase from the previous station's " +
                           number(hull.stations[i - 1].x) + " (non-monotone stations)");
    for (std::size_t j = 0; j < s.points.size(); ++j) {
      const OffsetPoint& p = s.points[j];
      if (!std::isfinite(p.y)) throw InputError(where(i, j), "y", "not a finite number");
      if (!std::isfinite(p.z)) throw InputError(where(i, j), "z", "not a finite number");
      if (p.y < 0.0) throw InputError(where(i, j), "y", "value " + number(p.y) + ": negative half-breadth");
      if (p.z < 0.0) throw InputError(where(i, j), "z", "value " + number(p.z) + " lies below the baseline (z >= 0)");
      if (j > 0 && p.z < s.points[j - 1].z)
        throw InputError(where(i, j), "z",
                         "value " + number(p.z) + " is below the previous point's " + number(s.points[j - 1].z) +
                             ": points must run from keel to deck");
    }
  }
  double widest = 0.0;
  for (const Station& s : hull.stations)
    for (const OffsetPoint& p : s.points) widest = std::max(widest, p.y);
  if (hull.demihull_separation > 0.0 && hull.demihull_separation < 2.0 * widest)
    throw InputError(source, "separation",
                     "value " + number(hull.demihull_separation) + " m is less than the demihull's beam " +
                         number(2.0 * widest) + " m: the demihulls would overlap");
}

}  // namespace seakeep::hullgen
