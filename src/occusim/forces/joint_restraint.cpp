// Joint restraints: swing-twist (or coordinate) angles, per-axis generalized torques, and the couple
// that does work against the angles' rates. Derivation: docs/joint-restraints.md, "Model equations".
#include "occusim/forces/joint_restraint.hpp"
#include "occusim/forces/elements.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "occusim/math/rotations.hpp"
#include "occusim/math/units.hpp"

namespace occusim::forces {

using model::RestraintAngles;
using model::RestraintAxis;
using model::Table;

namespace {

using units::kDegPerRad;

// ---- tables continued beyond their ends with the end segments' slopes --------------------------

std::size_t segment_of(const Table& t, double x) {
  const std::size_t n = t.x.size();
  if (x <= t.x.front()) return 0;
  if (x >= t.x[n - 1]) return n - 2;
  // Clamped: a NaN angle compares false with everything, upper_bound gives end(), and segment n - 1
  // made slope() read one element past the table (found under AddressSanitizer by fuzzing).
  const auto above = static_cast<std::size_t>(std::upper_bound(t.x.begin(), t.x.end(), x) - t.x.begin());
  return std::min(above, n - 1) - 1;
}

double slope(const Table& t, std::size_t i) { return (t.y[i + 1] - t.y[i]) / (t.x[i + 1] - t.x[i]); }

double extrapolated(const Table& t, double x) {
  if (t.x.size() < 2) return t.y.front();
  const std::size_t i = segment_of(t, x);
  return t.y[i] + slope(t, i) * (x - t.x[i]);
}

// Integral of `extrapolated` from x[0] to x (negative for x < x[0]): exact for piecewise-linear.
double integral_from_start(const Table& t, double x) {
  if (t.x.size() < 2) return t.y.front() * (x - t.x.front());
  const std::size_t j = segment_of(t, x);
  double sum = 0.0;
  for (std::size_t i = 0; i < j; ++i) sum += 0.5 * (t.y[i] + t.y[i + 1]) * (t.x[i + 1] - t.x[i]);
  const double h = x - t.x[j];
  return sum + t.y[j] * h + 0.5 * slope(t, j) * h * h;
}

bool one_sided(const Table& t) { return t.x.front() >= 0.0; }

// E(x): elastic resisting torque at x = a - neutral.
double elastic(const RestraintAxis& ax, double x) {
  if (ax.table.empty()) return ax.stiffness * x;
  if (one_sided(ax.table)) return std::copysign(extrapolated(ax.table, std::abs(x)), x);
  return extrapolated(ax.table, x);
}

// Integral of E from 0 to x.
double elastic_energy(const RestraintAxis& ax, double x) {
  if (ax.table.empty()) return 0.5 * ax.stiffness * x * x;
  const double at = one_sided(ax.table) ? std::abs(x) : x;
  return integral_from_start(ax.table, at) - integral_from_start(ax.table, 0.0);
}

// Excess beyond the range of motion: > 0 above limit_hi, < 0 below limit_lo, else 0.
double excess(const RestraintAxis& ax, double a) {
  if (a > ax.limit_hi) return a - ax.limit_hi;
  if (a < ax.limit_lo) return a - ax.limit_lo;
  return 0.0;
}

// ---- swing-twist helpers ----------------------------------------------------------------------

// g(theta) = theta / sin(theta) and g' = dg/d(cos theta) = (cos(theta) g - 1) / sin^2(theta),
// with series below theta = 1e-3 (g' = -1/3 - 2 theta^2/15 + O(theta^4)) to avoid cancellation.
void swing_scale(double theta, double rho, double c, double& g, double& g_prime) {
  if (theta < 1e-3) {
    g = 1.0 + theta * theta / 6.0;
    g_prime = -1.0 / 3.0 - 2.0 * theta * theta / 15.0;
    return;
  }
  const double r = std::max(rho, 1e-300);  // rho -> 0 only at the 180-degree singularity
  g = theta / r;
  g_prime = (c * g - 1.0) / (r * r);
}

// The joint's parent frame: the parent segment's axes, or the vehicle's for a root.
struct ParentFrame {
  const Mat3* R_IP;
  const Vec3* w_IP;
};
ParentFrame parent_frame(const model::Model& m, const model::Data& d, int k) {
  const int p = m.segments[static_cast<std::size_t>(k)].parent;
  if (p < 0) return {&d.vehicle.R_IV, &d.vehicle.w_IV};
  return {&d.seg[static_cast<std::size_t>(p)].R_IK, &d.seg[static_cast<std::size_t>(p)].w_IK};
}

// Couple (inertial components) whose generalized active forces on the joint's own speeds are tau:
// H^T T = tau for the columns H of the joint's partial angular velocities, T = H (H^T H)^-1 tau.
Vec3 coordinate_couple(const Mat3X& H, const Vec3& tau, int n) {
  if (n == 1) return H.col(0) * (tau(0) / H.col(0).squaredNorm());
  if (n == 2) {
    Eigen::Matrix<double, 3, 2> H2 = H.leftCols<2>();
    const Eigen::Matrix2d gram = H2.transpose() * H2;
    return H2 * gram.inverse() * tau.head<2>();
  }
  const Mat3 H3 = H.leftCols<3>();
  return H3.transpose().partialPivLu().solve(tau);
}

// Angles and rates of restraint e at the current state.
struct AnglesAndRates {
  Vec3 angle = Vec3::Zero(), rate = Vec3::Zero();
  Mat3 J = Mat3::Identity();  // swing-twist or Cardan angles only
};
AnglesAndRates measure(const model::Model& m, const model::State& s, const model::Data& d,
                       const model::JointRestraint& e) {
  AnglesAndRates out;
  const model::Segment& seg = m.segments[static_cast<std::size_t>(e.segment)];
  if (e.angles == RestraintAngles::Coordinates) {
    for (int i = 0; i < e.n_axes; ++i) {
      out.angle(i) = s.q(seg.q_index + i);
      out.rate(i) = s.u(seg.v_index + i);
    }
    return out;
  }
  const ParentFrame f = parent_frame(m, d, e.segment);
  const model::SegmentData& c = d.seg[static_cast<std::size_t>(e.segment)];
  const RotationAngles st = rotation_angles(e.angles, f.R_IP->transpose() * c.R_IK);
  out.angle = st.angle;
  out.J = st.J;
  out.rate.noalias() = st.J * (f.R_IP->transpose() * (c.w_IK - *f.w_IP));
  return out;
}

}  // namespace

// ---- public -------------------------------------------------------------------------------------

double restraint_swing(const model::Model& m, const model::Data& d, const model::JointRestraint& e) {
  if (e.angles != RestraintAngles::SwingTwist) return 0.0;
  const ParentFrame f = parent_frame(m, d, e.segment);
  const Vec3 z_P = f.R_IP->transpose() * d.seg[static_cast<std::size_t>(e.segment)].R_IK.col(2);
  return std::atan2(std::hypot(z_P.x(), z_P.y()), z_P.z());
}

double restraint_cardan_lateral(const model::Model& m, const model::Data& d, const model::JointRestraint& e) {
  if (e.angles != RestraintAngles::Cardan) return 0.0;
  const ParentFrame f = parent_frame(m, d, e.segment);
  return cardan_yxz(f.R_IP->transpose() * d.seg[static_cast<std::size_t>(e.segment)].R_IK).angle(1);
}

RotationAngles rotation_angles(model::RestraintAngles angles, const Mat3& R_PK) {
  return angles == RestraintAngles::Cardan ? cardan_yxz(R_PK) : swing_twist(R_PK);
}

RotationAngles swing_twist(const Mat3& R) {
  RotationAngles out;
  const Vec3 d = R.col(2);  // the child's z axis, parent components
  const double rho = std::hypot(d.x(), d.y());
  const double theta = std::atan2(rho, d.z());
  double g = 1.0, gp = 0.0;
  swing_scale(theta, rho, d.z(), g, gp);
  const double s_x = -g * d.y(), s_y = g * d.x();  // s = (theta / sin theta) (e_z x d)
  // Past kSwingGuard (far beyond any anatomical stop) the rate matrix keeps the scale factors of
  // kSwingGuard, so that it stays bounded near the singularity at 180 deg (the angles stay exact).
  double gJ = g, gpJ = gp;
  if (theta > kSwingGuard) swing_scale(kSwingGuard, std::sin(kSwingGuard), std::cos(kSwingGuard), gJ, gpJ);
  // G = ds/dd (extended off the unit sphere as s = g(d_z) (-d_y, d_x); only its tangential part matters)
  Eigen::Matrix<double, 2, 3> G;
  G << 0.0, -gJ, -d.y() * gpJ,  //
      gJ, 0.0, d.x() * gpJ;
  // s_dot = G d_dot, d_dot = w_rel_P x d = -[d]x w_rel_P
  const Eigen::Matrix<double, 2, 3> Js = -G * math::skew(d);
  // twist rate = w . d + kappa (e_z x s) . s_dot, kappa = (1 - cos theta) / theta^2 (right Jacobian of SO(3))
  const double half = 0.5 * theta;
  const double kappa = theta > 1e-8 ? 2.0 * std::pow(std::sin(half) / theta, 2) : 0.5;
  const Eigen::RowVector3d Jt = d.transpose() + kappa * (-s_y * Js.row(0) + s_x * Js.row(1));
  out.angle = Vec3(s_y, s_x, std::atan2(R(1, 0) - R(0, 1), R(0, 0) + R(1, 1)));
  out.J.row(0) = Js.row(1);
  out.J.row(1) = Js.row(0);
  out.J.row(2) = Jt;
  return out;
}

double axis_elastic_torque(const RestraintAxis& ax, double a) {
  const double e = excess(ax, a);
  const double stop = ax.stop_stiffness * e + ax.stop_cubic * e * e * e;
  return -elastic(ax, a - ax.neutral) - stop;
}

double axis_torque(const RestraintAxis& ax, double a, double a_rate) {
  double tau = axis_elastic_torque(ax, a) - ax.damping * a_rate;
  if (ax.friction.mu > 0.0) tau -= ax.friction.mu * std::clamp(a_rate / ax.friction.v_slip, -1.0, 1.0);
  return tau;
}

double axis_energy(const RestraintAxis& ax, double a) {
  const double e = excess(ax, a);
  const double e2 = e * e;
  return elastic_energy(ax, a - ax.neutral) + 0.5 * ax.stop_stiffness * e2 + 0.25 * ax.stop_cubic * e2 * e2;
}

namespace {

// Beyond the cone of a swing stop by e > 0: the stop's torque magnitude k e + k_c e^3 and its
// energy 1/2 k e^2 + 1/4 k_c e^4 (model::SwingStop); zero inside.
double swing_excess(const model::SwingStop& c, double theta) { return std::max(0.0, theta - c.limit); }
double swing_stop_torque(const model::SwingStop& c, double theta) {
  const double e = swing_excess(c, theta);
  return c.stiffness * e + c.cubic * e * e * e;
}
double swing_stop_energy(const model::SwingStop& c, double theta) {
  const double e2 = std::pow(swing_excess(c, theta), 2);
  return 0.5 * c.stiffness * e2 + 0.25 * c.cubic * e2 * e2;
}
bool has_swing_stop(const model::JointRestraint& e) {
  return e.angles == RestraintAngles::SwingTwist && e.swing_stop.active();
}

// Adds the swing stop's generalized torques -S(theta) (flexion, lateral) / theta, the gradient of
// its energy: d theta / d flexion = flexion / theta (theta = hypot(flexion, lateral)).
void add_swing_stop(const model::JointRestraint& e, const Vec3& angle, Vec3& tau) {
  const double theta = std::hypot(angle(0), angle(1));
  const double S = swing_stop_torque(e.swing_stop, theta);
  if (S == 0.0 || theta == 0.0) return;  // inside the cone (a limit > 0 keeps theta > 0 beyond it)
  tau(0) -= S * angle(0) / theta;
  tau(1) -= S * angle(1) / theta;
}

// Generalized torques tau of restraint e and the couple T_I (inertial components) they form.
struct RestraintLoad {
  AnglesAndRates ar;
  Vec3 tau = Vec3::Zero();
  Vec3 T_I = Vec3::Zero();
};
RestraintLoad restraint_load(const model::Model& m, const model::State& s, const model::Data& d,
                             const model::JointRestraint& e) {
  RestraintLoad out;
  out.ar = measure(m, s, d, e);
  for (int i = 0; i < e.n_axes; ++i)
    out.tau(i) = axis_torque(e.axis[static_cast<std::size_t>(i)], out.ar.angle(i), out.ar.rate(i));
  if (has_swing_stop(e)) add_swing_stop(e, out.ar.angle, out.tau);
  const auto k = static_cast<std::size_t>(e.segment);
  if (e.angles == RestraintAngles::Coordinates) {
    out.T_I = coordinate_couple(d.seg[k].H, out.tau, e.n_axes);
  } else {
    const ParentFrame f = parent_frame(m, d, e.segment);
    out.T_I.noalias() = *f.R_IP * (out.ar.J.transpose() * out.tau);
  }
  return out;
}

}  // namespace

Vec3 joint_restraint_couple(const model::Model& m, const model::State& s, const model::Data& d,
                            const model::JointRestraint& e) {
  return restraint_load(m, s, d, e).T_I;
}

void apply_joint_restraints(const model::Model& m, const model::State& s, model::Data& d) {
  for (const model::JointRestraint& e : m.joint_restraints) {
    const RestraintLoad l = restraint_load(m, s, d, e);
    for (int i = 0; i < e.n_axes; ++i) {
      d.element_out(e.channel_offset + 2 * i) = l.ar.angle(i) * kDegPerRad;
      d.element_out(e.channel_offset + 2 * i + 1) = l.tau(i);
    }
    const auto k = static_cast<std::size_t>(e.segment);
    d.seg[k].M += l.T_I;
    const int p = m.segments[k].parent;
    if (p >= 0) d.seg[static_cast<std::size_t>(p)].M -= l.T_I;
  }
}

// Passive: a restraint only gives back what it stored.
ActiveEnergy active_energy_joint_restraints(const model::Model&, const model::Data&) { return {}; }
// No derived constants (`neutral_deg: hold` is resolved by the loader, load_joint_restraints.cpp).
void fit_joint_restraints(model::Model&, const model::Data&, std::vector<FitProblem>&) {}

double joint_restraint_energy(const model::Model& m, const model::State& s, const model::Data& d) {
  double V = 0.0;
  for (const model::JointRestraint& e : m.joint_restraints) {
    const AnglesAndRates ar = measure(m, s, d, e);
    for (int i = 0; i < e.n_axes; ++i) V += axis_energy(e.axis[static_cast<std::size_t>(i)], ar.angle(i));
    if (has_swing_stop(e)) V += swing_stop_energy(e.swing_stop, std::hypot(ar.angle(0), ar.angle(1)));
  }
  return V;
}

}  // namespace occusim::forces
