// The time-domain craft (docs/simulation.md): state vector, parameters and the right-hand side.
// State y = (u, v, w, p, q, r | x0, y0, z0 | phi, theta, psi | p_1 .. p_n): body velocities at G
// (body axes), G in earth axes (X along the course, z0 up from the calm surface), Euler angles
// (rigid_body.hpp) and one gauge pressure per cushion cell (cushion_dynamics.hpp). Equations:
//   (M_rb + A) nu' = F_gravity + F_cushion + F_hull + F_seal + F_thrust - C(nu) nu
//                    - B (nu - nu_0) - K eta + F_lin(t) + F_static        (seed 000 eq. 1),
// kinematics x0' = R nu_lin, Euler rates from the body rates (eqs. 62-63), cells from (1.1).
// A, B: the strip radiation coefficients at one encounter frequency ("constant" memory: seed
// 000's frequency-independent coefficients), or with radiation memory (Cummins 1962) A = A_inf,
// B = B_inf (+ viscous terms), K - C_mem and the convolution mu(t) = -int K(t - s) eta'(s) ds
// added to the right-hand side (docs/theory/radiation_memory.md 1); K: the user's springs; F_lin: the linear wave
// excitation the instantaneous-section Froude-Krylov model does not hold (diffraction and the
// Smith depth correction of the strip forces, regular waves); F_static: the equilibrium's
// residual moments (seed 000 subtracts them likewise, WM = WM - WMO), so calm water is a fixed
// point of the equations.
#pragma once

#include <complex>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "seakeep/strip/radiation_memory.hpp"
#include "seakeep/timedomain/cushion_dynamics.hpp"
#include "seakeep/timedomain/rigid_body.hpp"
#include "seakeep/timedomain/sidehulls.hpp"
#include "seakeep/timedomain/vehicle_waves.hpp"
#include "seakeep/timedomain/wave_field.hpp"

namespace seakeep::timedomain {

inline constexpr std::size_t kBodyStates = 12;

using Vec6c = Eigen::Matrix<std::complex<double>, 6, 1>;

// Re(amplitude * force * exp(i omega t)) * ramp(t), body axes about G.
struct LinearExcitation {
  Vec6c force = Vec6c::Zero();
  double omega = 0.0;
  std::complex<double> amplitude = 0.0;
};

struct CraftModel {
  RigidBody body;
  double z_g = 0.0;    // G above the calm waterplane at equilibrium [m]
  double speed = 0.0;  // course speed held by the thrust [m/s]
  double g = 9.80665;
  Mat6 added_mass = Mat6::Zero(), damping = Mat6::Zero(), stiffness = Mat6::Zero();  // about G, body axes
  // Radiation memory (memory = "cummins"): the retardation functions about G acting on eta'
  // (added_mass then holds A_inf, damping B_inf plus the viscous terms, stiffness K - C); empty:
  // constant coefficients. run() owns the convolution's history.
  std::shared_ptr<const strip::RetardationFunctions> memory;
  Vec6 static_load = Vec6::Zero();  // earth axes (force, moment about G); set by balance()
  std::vector<LinearExcitation> excitation;
  std::function<double(double)> excitation_ramp;  // empty: 1
  // Thrust holds the speed: thrust = calm-water drag at the course speed (seed 000 code THRUST,
  // TX = TXO), plus a governor -m (u - U) / tau on the surge velocity.
  double speed_time_constant = 20.0;  // tau [s]
  // Course keeping (the waterjets' steering, seed 000 section 2.2 F_control): a PD autopilot
  // N = -I_zz (w_c^2 psi + 2 0.7 w_c psi'), w_c = 2 pi / course_period; 0 = free yaw (the
  // frequency-domain model has no yaw restoring).
  double course_period = 0.0;  // [s]
  std::optional<Sidehulls> hulls;
  std::optional<CushionModel> cushion;
  std::shared_ptr<const WaveField> wave = std::make_shared<CalmWater>();
  // Cushion-generated waves (vehicle_waves.hpp; seed 001): empty = none. run() owns the history.
  std::shared_ptr<const VehicleWaveModel> vehicle_waves;
  double x_bow = 0.0, x_stern = 0.0;  // body x of the points where the wave is reported [m]

  std::size_t state_size() const { return kBodyStates + (cushion ? cushion->cells.size() : 0); }
};

// One evaluation of the right-hand side with what the outputs need.
struct Evaluation {
  Vec6 nu_dot = Vec6::Zero();
  Vec3 acceleration = Vec3::Zero();  // of G, earth axes [m/s^2]
  HullLoads hull;
  CushionLoads cushion;
  double leakage_flow = 0.0;
};

// memory: the convolution of m.memory holding the accepted history (null: no memory force);
// cushion_wave: the water surface the cushion sees (null: m.wave; else the incident waves plus
// the cushion-generated ones).
void derivatives(const CraftModel& m, const std::vector<double>& y, std::vector<double>& dy, double t,
                 Evaluation* ev = nullptr, const strip::MemoryConvolution* memory = nullptr,
                 const WaveField* cushion_wave = nullptr);
// eta' = (x0' - U, y0', z0', Euler rates): the seakeeping-frame velocity the radiation acts on.
Vec6 seakeeping_velocity(const CraftModel& m, const std::vector<double>& y);
// The calm-water equilibrium: G at (0, 0, z_g), level, moving at the speed, cells at p0.
std::vector<double> equilibrium_state(const CraftModel& m);
// Sets static_load and the cells' flow corrections so that the equilibrium is exact; returns
// their size relative to the weight and the equilibrium flow (for the warnings).
struct BalanceReport {
  double force = 0.0, moment = 0.0;  // |F_static| / W, |M_static| / (W L)
  double flow = 0.0;                 // largest |flow correction| / Q0
};
BalanceReport balance(CraftModel& m, double length);

}  // namespace seakeep::timedomain
