// PDSTRIP's section (offset) file (FORMATS.md; PDSTRIP's reader, subroutine sectiondata of
// pdstrip.f90): list-directed numbers
//   nse sym tg                       number of sections, symmetric (T/F), reference draft
//   x nof ngap [gap(1..ngap)]        per section, then nof y values, then nof z values
// with x forward, y to port, z up. A symmetric section runs from the keel on the centreplane to
// the waterline (PDSTRIP needs its last point on the still waterline zwl of its main input), so
// the hull read from it ends at that waterline. z is taken as the height above the baseline;
// a lowest point below z = 0 is refused. Asymmetric sections (sym = F, starboard waterline over
// the keel to the port waterline) are accepted when they are point-wise mirror-symmetric, and
// the port half is kept. Sections with gaps (several pieces) are refused: give one demihull in
// the native format with a separation.
#pragma once

#include <istream>
#include <string>

#include "seakeep/hullgen/hull.hpp"

namespace seakeep::hullgen {

Hull parse_pdstrip_sections(std::istream& in, const std::string& source, double unit_scale = 1.0);

}  // namespace seakeep::hullgen
