// The native offsets format (docs/hull_formats.md): a header naming the format, its units and
// axes, then stations, each a list of (z, half-breadth) points from keel to deck, with an
// optional keel rise per station and chine (knuckle) marks on points. Converted to hull axes and
// metres (hull.hpp) when read; written in metres, x forward, z up from the baseline.
//
//   seakeep-offsets 1
//   units mm                  # m, mm, cm, ft, in
//   x-axis forward            # or aft: the file's x grows towards the stern (x -> -x)
//   z-datum 0                 # height of the file's z = 0 above the baseline (file units)
//   separation 6000           # optional: one demihull of a pair, centreplanes this far apart
//   station 0 keel 120        # x [keel rise: keel height above the baseline]
//   150 0                     # z y [chine]
//   900 2400 chine
#pragma once

#include <istream>
#include <optional>
#include <string>

#include "seakeep/hullgen/hull.hpp"

namespace seakeep::hullgen {

// `option_scale`: metres per unit given on the command line (or in a case file). The file's own
// `units` line wins when present; both present and different is an error (InputError).
Hull parse_native_offsets(std::istream& in, const std::string& source, std::optional<double> option_scale = {});
std::string format_native_offsets(const Hull& hull);

}  // namespace seakeep::hullgen
