#include "seakeep/hullgen/demihull_pair.hpp"

#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::hullgen {

void DemihullPairParameters::validate() const {
  demihull.validate();
  core::check::positive(separation, "separation");
  if (!(separation > demihull.beam))
    throw core::InputError("", "separation",
                           "value " + core::check::number(separation) + " m must exceed the demihull beam " +
                               core::check::number(demihull.beam) + " m (the hulls would overlap)");
}

Hull wigley_catamaran(const DemihullPairParameters& p) {
  p.validate();
  Hull hull = wigley_hull(p.demihull);
  hull.name = "wigley catamaran";
  hull.demihull_separation = p.separation;
  check_hull(hull, hull.name);
  return hull;
}

}  // namespace seakeep::hullgen
