// 6-DOF value types shared by the parts that add terms to the equations of motion (strip, foils).
// Ship axes about O (docs/conventions.md): modes surge, sway, heave, roll, pitch, yaw = 0..5;
// harmonic factor e^{i omega_e t}, forces per unit wave amplitude with the crest at O.
#pragma once

#include <complex>
#include <string>

#include <Eigen/Dense>

namespace seakeep::core {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix6cd = Eigen::Matrix<std::complex<double>, 6, 6>;
using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

// Linear terms one component (a foil element, a viscous roll model, a mooring) adds at one
// encounter frequency: the left side gains -w^2 A + i w B + C, the right side gains `force`.
struct ForceContribution {
  std::string name;
  Matrix6d added_mass = Matrix6d::Zero();  // kg, kg m, kg m^2
  Matrix6d damping = Matrix6d::Zero();     // N s/m, N m s/rad ...
  Matrix6d stiffness = Matrix6d::Zero();   // N/m, N m/rad ...
  Vector6cd force = Vector6cd::Zero();     // N/m, N m/m (per metre of wave amplitude)
};

}  // namespace seakeep::core
