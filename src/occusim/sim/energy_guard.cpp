// Runaway-energy check of the run loop (docs/reliability.md "Numerical failure").
//
// Bound. Relative to the vehicle frame V the occupant's kinetic energy T obeys
//   dT/dt = P_elements + sum_k m_k (g - a_V(G_k)) . v_k + (pseudo-torques on the rotations),
// where a_V(G_k) = a_IV + alpha_IV x r_k + w_IV x (w_IV x r_k) is the acceleration of the frame point
// at G_k (the Coriolis force does no work). Passive elements (springs, dampers, friction, contact)
// only give back what they stored, so apart from the energy stored or injected by the elements,
// dT/dt <= A(t) sum_k m_k |v_k| <= A(t) sqrt(2 M T) (Cauchy-Schwarz), with
//   A(t) = |g| + |a_IV| + (|alpha_IV| + |w_IV|^2) r_max + |alpha_IV| * 1 m (rotations),
// hence d sqrt(T)/dt <= sqrt(M/2) A(t) and
//   sqrt(T(t)) <= sqrt(T(0) + E_active) + sqrt(M/2) * (integral of A dt + 2 v_intrusion,max).
// E_active is an allowance for energy the elements may inject or hold at t = 0: 1/2 M (3 m/s)^2
// plus what each element type declares (forces::active_energy: 10 kN times each pretensioner's
// retraction length, the energy of the springs at the start), and v_intrusion the largest speed of a prescribed intrusion. A numerical blow-up grows T
// exponentially, so the check uses a factor kFactor = 10 above this bound (a physical run stays
// below the bound itself) and is blind only to slow, bounded errors.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "occusim/forces/elements.hpp"
#include "occusim/sim/system.hpp"

namespace occusim::sim {

namespace {
constexpr double kFactor = 10.0;             // margin over the physical bound
constexpr double kActiveSpeed = 3.0;         // [m/s] allowance for energy stored at t = 0
constexpr double kRotationArm = 1.0;         // [m] arm for the vehicle's angular acceleration on rotations

// Kinetic energy of segment k relative to the vehicle frame [J].
double relative_kinetic_energy(const model::Model& m, const model::Data& d, std::size_t k) {
  const auto& veh = d.vehicle;
  const auto& sd = d.seg[k];
  const Vec3 r = sd.p_IG - veh.p_IV;
  const Vec3 v_rel = sd.v_IG - veh.v_IV - veh.w_IV.cross(r);
  const Vec3 w_rel = sd.w_IK - veh.w_IV;
  const Mat3 I_I = sd.R_IK * m.segments[k].inertia_G * sd.R_IK.transpose();
  return 0.5 * m.segments[k].mass * v_rel.squaredNorm() + 0.5 * w_rel.dot(I_I * w_rel);
}

// A(t) of the header comment, at the current kinematics.
double frame_acceleration_bound(const model::Model& m, const model::Data& d) {
  const auto& veh = d.vehicle;
  double r_max = 0.0;
  for (const auto& sd : d.seg) r_max = std::max(r_max, (sd.p_IG - veh.p_IV).norm());
  const double alpha = veh.alpha_IV.norm();
  return m.gravity_I.norm() + veh.a_IV.norm() + (alpha + veh.w_IV.squaredNorm()) * r_max + alpha * kRotationArm;
}
}  // namespace

EnergyTotals relative_kinetic_energy(const model::Model& m, const model::Data& d) {
  EnergyTotals e;
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    const double t = relative_kinetic_energy(m, d, k);
    e.total += t;
    if (t > e.largest) e.largest = t, e.segment = static_cast<int>(k);
  }
  return e;
}

void EnergyGuard::start(const model::Model& m, const model::Data& d, double t) {
  const double mass = m.total_mass();
  const forces::ActiveEnergy active = forces::active_energy(m, d);
  root_start = std::sqrt(relative_kinetic_energy(m, d).total + 0.5 * mass * kActiveSpeed * kActiveSpeed + active.energy);
  speed = 2.0 * active.intrusion_speed;
  half_mass_root = std::sqrt(0.5 * mass);
  t_last = t;
  a_last = frame_acceleration_bound(m, d);
  started = true;
}

bool EnergyGuard::check(const model::Model& m, const model::Data& d, double t, Result& r) {
  if (!started) {
    start(m, d, t);
    return true;
  }
  const double a = frame_acceleration_bound(m, d);
  speed += std::max(a, a_last) * std::max(0.0, t - t_last);  // the larger end: conservative
  a_last = a;
  t_last = t;
  const double bound = kFactor * std::pow(root_start + half_mass_root * speed, 2);
  const EnergyTotals e = relative_kinetic_energy(m, d);
  if (!(e.total > bound)) return true;  // NaN is left to the non-finite check
  std::ostringstream msg;
  msg << "runaway energy at t = " << t << " s: the kinetic energy relative to the vehicle, " << e.total
      << " J, exceeds " << kFactor << " times the most the pulse, gravity and the restraints can give ("
      << bound / kFactor << " J; docs/reliability.md)";
  if (e.segment >= 0)
    msg << "; segment \"" << m.segments[e.segment].name << "\" holds " << e.largest << " J";
  r.outcome = Outcome::RunawayEnergy;
  r.t_end = t;
  r.message = msg.str();
  return false;
}

}  // namespace occusim::sim
