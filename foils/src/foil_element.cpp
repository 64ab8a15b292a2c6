#include "seakeep/foils/foil_element.hpp"

#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::foils {

namespace check = core::check;

void FoilElement::validate(const std::string& where) const {
  const std::string p = name.empty() ? std::string("element.") : name + ".";
  check::positive(span, p + "span", where);
  check::positive(chord, p + "chord", where);
  check::finite(x, p + "x", where);
  check::finite(y, p + "y", where);
  check::finite(z, p + "z", where);
  check::in_range(dihedral, 0.0, core::kPi, p + "dihedral", where);
  check::positive(lift_slope, p + "lift_slope", where);
  check::finite(lift_slope_depth, p + "lift_slope_depth", where);
  check::non_negative(aspect_constant, p + "aspect_constant", where);
  const double z_top = z + 0.5 * span * std::abs(std::sin(dihedral));
  if (!surface_piercing && z_top >= 0.0)
    throw core::InputError(where, p + "z",
                           "element reaches z = " + check::number(z_top) +
                               " m, at or above the waterline: lower it or set surface_piercing = true");
  if (surface_piercing && std::abs(z_top) > 1e-3 * span)
    throw core::InputError(where, p + "z",
                           "a surface-piercing element is given by its immersed part: its upper end must be at the "
                           "waterline (z + span/2 |sin dihedral| = 0), not at z = " + check::number(z_top) + " m");
  if (mirrored && y == 0.0)
    throw core::InputError(where, p + "mirrored", "a mirrored pair needs y != 0 (a centreplane element is given once)");
}

void FoilSystem::validate(const std::string& where) const {
  check::non_negative(volume, "volume", where);
  check::finite(x_b, "x_b", where);
  check::finite(z_b, "z_b", where);
  if (volume > 0.0 && z_b >= 0.0) throw core::InputError(where, "z_b", "the foils' centre of buoyancy must be under water");
  if (deployed && elements.empty()) throw core::InputError(where, "elements", "foils down needs at least one element");
  for (const auto& e : elements) e.validate(where);
}

FoilElement from_report_axes(const ReportElement& r) {
  FoilElement e;
  e.span = r.span;
  e.chord = r.chord;
  e.x = -r.x_aft;
  e.y = -r.y_starboard;
  e.z = r.z;
  e.dihedral = core::kPi - r.dihedral;
  e.mirrored = r.mirrored;
  return e;
}

}  // namespace seakeep::foils
