// Physical and mathematical constants (SI).
#pragma once

#include <numbers>

namespace seakeep::core {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kGravity = 9.80665;         // m/s^2, standard gravity (CGPM 1901)
inline constexpr double kRhoSeaWater = 1025.0;      // kg/m^3, ITTC nominal sea water
inline constexpr double kRhoFreshWater = 1000.0;    // kg/m^3
inline constexpr double kEulerGamma = std::numbers::egamma;

}  // namespace seakeep::core
