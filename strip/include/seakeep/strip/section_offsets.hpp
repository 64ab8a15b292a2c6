// Section offsets: a half section as ordered points (y, z) from the keel on the centreline to the
// waterline, in metres (y >= 0 to port, z <= 0 below the calm waterline). File form: CSV with a
// header naming the columns `y,z` (any order, '#' comments allowed), one point per line.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "seakeep/strip/section_shape.hpp"

namespace seakeep::strip {

// Checks the rules of a physical section and throws InputError naming source, line and field:
// at least 3 points; the first on the centreline (y = 0) below the waterline (draft > 0); the
// last on the waterline (z = 0) off the centreline (beam > 0); y >= 0 and z <= 0 everywhere;
// z non-decreasing from keel to waterline, y increasing along any horizontal run (so the contour
// cannot cross itself); no repeated points. `lines` (same size as points, or empty) gives the
// line number of each point for messages. Tolerance for "on the line": 1e-9 of the section size.
void check_section_offsets(const std::vector<Point>& points, const std::string& source,
                           const std::vector<long>& lines = {});

std::vector<Point> parse_section_offsets(std::istream& in, const std::string& source);
std::vector<Point> read_section_offsets(const std::string& path);

}  // namespace seakeep::strip
