#include "seakeep/foils/foil_element.hpp"

#include <cmath>

#include "seakeep/core/constants.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/validate.hpp"

namespace seakeep::foils {

namespace check = core::check;

void FoilElement::validate(const std::string& where) const {
  const std::string p = name.empty() ? std::string("element.") : name + ".";
  // Bounds keep the products finite: a craft's foils, not a continent.
  check::positive(span, p + "span", where);
  check::at_most(span, 1e3, p + "span", where);
  check::positive(chord, p + "chord", where);
  check::at_most(chord, 1e3, p + "chord", where);
  check::at_most(span / chord, 1e4, p + "span / chord", where);
  check::in_range(x, -1e4, 1e4, p + "x", where);
  check::in_range(y, -1e4, 1e4, p + "y", where);
  check::in_range(z, -1e4, 1e4, p + "z", where);
  check::in_range(dihedral, 0.0, core::kPi, p + "dihedral", where);
  check::in_range(lift_slope, 1e-6, 100.0, p + "lift_slope", where);
  check::in_range(lift_slope_depth, -1e3, 1e3, p + "lift_slope_depth", where);
  check::in_range(aspect_constant, 0.0, 1e3, p + "aspect_constant", where);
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
  check::in_range(volume, 0.0, 1e6, "volume", where);
  check::in_range(x_b, -1e4, 1e4, "x_b", where);
  check::in_range(z_b, -1e4, 1e4, "z_b", where);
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
