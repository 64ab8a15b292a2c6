// Hull offsets files. The long CSV form is always accepted: a header naming the columns x, z, y
// (any order, '#' comments), one offset point per line; rows with the same x form a station, in
// any order (they are sorted by x, then z, then y). x forward from the file's origin, z up from
// the baseline, y the half-breadth. Lengths are converted to metres at the boundary by `unit_scale`
// (1 for m, 1e-3 for mm, 0.3048 for ft).
#pragma once

#include <istream>
#include <string>

#include "seakeep/hullgen/hull.hpp"

namespace seakeep::hullgen {

// Metres per file unit for "m", "mm", "cm", "ft", "in"; throws InputError for anything else.
double length_unit_scale(const std::string& unit);

Hull parse_long_csv(std::istream& in, const std::string& source, double unit_scale = 1.0);
Hull read_long_csv(const std::string& path, double unit_scale = 1.0);
std::string format_long_csv(const Hull& hull);

}  // namespace seakeep::hullgen
