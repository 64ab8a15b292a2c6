#include "seakeep/timedomain/craft_model.hpp"

#include <algorithm>
#include <cmath>

namespace seakeep::timedomain {

std::vector<double> equilibrium_state(const CraftModel& m) {
  std::vector<double> y(m.state_size(), 0.0);
  y[0] = m.speed;
  y[8] = m.z_g;
  if (m.cushion)
    for (std::size_t i = 0; i < m.cushion->cells.size(); ++i) y[kBodyStates + i] = m.cushion->cells[i].p0;
  return y;
}

Vec6 seakeeping_velocity(const CraftModel& m, const std::vector<double>& y) {
  Vec6 nu;
  for (int i = 0; i < 6; ++i) nu(i) = y[i];
  const Vec3 v_g = rotation(y[9], y[10], y[11]) * nu.head<3>();
  Vec6 eta_dot;
  eta_dot << v_g(0) - m.speed, v_g(1), v_g(2), euler_rates(y[9], y[10], nu.tail<3>());
  return eta_dot;
}

void derivatives(const CraftModel& m, const std::vector<double>& y, std::vector<double>& dy, double t, Evaluation* ev,
                 const strip::MemoryConvolution* memory, const WaveField* cushion_wave) {
  Evaluation local;
  Evaluation& e = ev ? *ev : local;
  Vec6 nu;
  for (int i = 0; i < 6; ++i) nu(i) = y[i];
  const Vec3 x_g(y[6], y[7], y[8]);
  const double phi = y[9], theta = y[10], psi = y[11];
  const Mat3 r = rotation(phi, theta, psi);
  const Vec3 v_g = r * nu.head<3>();
  Vec3 force = Vec3(0.0, 0.0, -m.body.mass * m.g), moment = Vec3::Zero();  // earth axes, about G
  if (m.hulls) {
    e.hull = sidehull_loads(*m.hulls, x_g, r, *m.wave, t);
    force += e.hull.force;
    moment += e.hull.moment;
  }
  std::vector<double> p;
  if (m.cushion) {
    p.assign(y.begin() + kBodyStates, y.end());
    e.cushion = cushion_loads(*m.cushion, m.hulls ? &*m.hulls : nullptr, {x_g, r, v_g, nu.tail<3>()}, p, cushion_wave ? *cushion_wave : *m.wave, t);
    force += e.cushion.force;
    moment += e.cushion.moment;
  }
  // The equilibrium's residual load turns with the heading only (it trims the craft, like seed
  // 000's WMO), so a calm-water equilibrium stays one at any roll, pitch and yaw.
  const Mat3 rz = rotation(0.0, 0.0, psi);
  force += rz * m.static_load.head<3>();
  moment += rz * m.static_load.tail<3>();
  Vec6 f;
  f.head<3>() = r.transpose() * force;
  f.tail<3>() = r.transpose() * moment;
  f += -coriolis(m.body, nu);
  f(0) -= m.body.mass * (v_g(0) - m.speed) / m.speed_time_constant;
  // Radiation, springs and the linear excitation act in the seakeeping frame (earth axes moving
  // at the course speed; docs/conventions.md) on the motions eta about G, as in the frequency
  // domain: eta' = (x0' - U, y0', z0', Euler rates), eta'' = J nu' + j with J = diag(R, I) and
  // j = (R (w x v), 0) (small-angle rotational part). Body axes would add U q to heave and
  // -U r to sway: spurious stiffness B33 U eta5 and the like.
  const Vec3 w_body = nu.tail<3>();
  const Vec3 rates = euler_rates(phi, theta, w_body);
  Vec6 eta_dot, eta;
  eta_dot << v_g(0) - m.speed, v_g(1), v_g(2), rates;
  eta << x_g(0) - m.speed * t, x_g(1), x_g(2) - m.z_g, phi, theta, psi;
  Vec6 j = Vec6::Zero();
  j.head<3>() = r * w_body.cross(nu.head<3>());
  Vec6 f_sk = -m.damping * eta_dot - m.stiffness * eta - m.added_mass * j;
  if (memory) f_sk += memory->force(t, eta_dot);
  if (m.course_period > 0.0) {
    const double wc = 2.0 * 3.141592653589793 / m.course_period, izz = m.body.inertia(2, 2) + m.added_mass(5, 5);
    f_sk(5) -= izz * (wc * wc * psi + 1.4 * wc * rates(2));
  }
  if (!m.excitation.empty()) {
    const double ramp = m.excitation_ramp ? m.excitation_ramp(t) : 1.0;
    for (const LinearExcitation& x : m.excitation)
      f_sk += ramp * (x.amplitude * x.force * std::exp(std::complex<double>(0.0, x.omega * t))).real();
  }
  Mat6 jm = Mat6::Identity();
  jm.topLeftCorner<3, 3>() = r;
  f += jm.transpose() * f_sk;
  Mat6 mass = jm.transpose() * m.added_mass * jm;
  mass.topLeftCorner<3, 3>() += m.body.mass * Mat3::Identity();
  mass.bottomRightCorner<3, 3>() += m.body.inertia;
  e.nu_dot = mass.partialPivLu().solve(f);
  e.acceleration = r * (e.nu_dot.head<3>() + w_body.cross(nu.head<3>()));
  dy.assign(y.size(), 0.0);
  for (int i = 0; i < 6; ++i) dy[i] = e.nu_dot(i);
  for (int i = 0; i < 3; ++i) dy[6 + i] = v_g(i);
  for (int i = 0; i < 3; ++i) dy[9 + i] = rates(i);
  if (m.cushion) cushion_rates(*m.cushion, e.cushion, p, e.acceleration(2), dy.data() + kBodyStates, &e.leakage_flow);
}

BalanceReport balance(CraftModel& m, double length) {
  BalanceReport rep;
  m.static_load.setZero();
  if (m.cushion)
    for (auto& c : m.cushion->cells) c.flow_correction = 0.0;
  const auto wave = m.wave;
  const auto excitation = m.excitation;
  m.wave = std::make_shared<CalmWater>();
  m.excitation.clear();
  const std::vector<double> y = equilibrium_state(m);
  std::vector<double> dy;
  Evaluation e;
  derivatives(m, y, dy, 0.0, &e);
  // The static load that cancels the residual: mass * nu' (the equations are linear in it).
  Mat6 mass = m.added_mass;
  mass.topLeftCorner<3, 3>() += m.body.mass * Mat3::Identity();
  mass.bottomRightCorner<3, 3>() += m.body.inertia;
  m.static_load = -(mass * e.nu_dot);
  derivatives(m, y, dy, 0.0, &e);  // again with the load: a_z = 0 for the vent law
  const double w = m.body.mass * m.g;
  rep.force = m.static_load.head<3>().norm() / w;
  rep.moment = m.static_load.tail<3>().norm() / (w * std::max(length, 1e-9));
  if (m.cushion)
    for (std::size_t i = 0; i < m.cushion->cells.size(); ++i) {
      // dp/dt = (supply - leak) / C: the correction is C dp/dt with the sign reversed.
      auto& c = m.cushion->cells[i];
      const double vol = e.cushion.volume[i];
      const double comp = vol / (m.cushion->craft.air.polytropic_n * (m.cushion->craft.air.p_atm + c.p0));
      c.flow_correction = -comp * dy[kBodyStates + i];
      const double q0 = std::max(e.cushion.inflow[i], 1e-12);
      rep.flow = std::max(rep.flow, std::abs(c.flow_correction) / q0);
    }
  m.wave = wave;
  m.excitation = excitation;
  return rep;
}

}  // namespace seakeep::timedomain
