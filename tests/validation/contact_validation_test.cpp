// Contact in motion (forces/contact_plane.cpp, contact_pair.cpp): the restitution of a ball
// dropped on a spring-damper plane against the linear-dashpot solution, energy conservation of
// elastic contact and dissipation by damping, friction and hysteresis, momentum balance of a
// colliding pair, planes that move with an intrusion table or with the vehicle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../support/momentum.hpp"
#include "../support/small_models.hpp"
#include "occusim/dynamics/kinematics.hpp"
#include "occusim/sim/run.hpp"
#include "occusim/math/units.hpp"

namespace occusim {
namespace {

using units::kPi;

model::Segment ball(const std::string& name, double mass, const Vec3& p_V, const Vec3& v_V,
                    const Quat& q_VK = Quat::Identity(), const Vec3& w_K = Vec3::Zero()) {
  model::Segment s;
  s.name = name;
  s.joint = model::JointType::Free;
  s.mass = mass;
  s.inertia_G = Vec3(0.004, 0.005, 0.003).asDiagonal();
  s.q0 = VecX(7);
  s.q0 << p_V, q_VK.w(), q_VK.x(), q_VK.y(), q_VK.z();
  s.u0 = VecX(6);
  s.u0 << v_V, w_K;
  return s;
}

using test::plane_segment;

model::ContactPlane plane(const std::string& name, const Vec3& point, const Vec3& normal,
                          std::vector<model::PlaneSegment> segs) {
  model::ContactPlane p;
  p.name = name;
  p.point_V = point;
  p.normal_V = normal.normalized();
  p.segments = std::move(segs);
  return p;
}

sim::Options contact_options(double duration, double rate = 2000.0) { return test::tight_options(duration, rate, 1e-10, 2e-4); }

using test::element_channel;

// A sphere of radius 0.05 m and mass 2 kg moving at v0 = 2 m/s along +z into a floor at z = 0.1
// (normal -z), no gravity; returns its velocity along z once the contact is over.
double rebound_velocity(double k, double c, double permanent_fraction, double* d_max = nullptr) {
  model::Model spec;
  spec.gravity_I.setZero();
  spec.segments = {ball("ball", 2.0, Vec3::Zero(), Vec3(0, 0, 2.0))};
  model::Model m = model::build(spec);
  auto ps = plane_segment(0, Vec3::Constant(0.05), k, c);
  ps.law.permanent_fraction = permanent_fraction;
  m.contacts.planes = {plane("floor", Vec3(0, 0, 0.1), -Vec3::UnitZ(), {ps})};
  model::finalize_elements(m);
  double v_end = 0.0;
  const auto r = sim::run(m, contact_options(0.08), [&](const model::State& s, const model::Data& d) {
    v_end = d.seg[0].v_IG.z();
    if (d_max && m.nw > 0) *d_max = s.w[0];
  });
  EXPECT_TRUE(r.completed()) << r.message;
  return v_end;
}

// Restitution of the compression-only linear spring-dashpot: the contact ends when the force
// k x + c x' returns to zero (not when x does), with x(t) = v0/wd e^(-z wn t) sin(wd t).
double restitution_by_root(double zeta) {
  const double wn = 1.0, wd = std::sqrt(1 - zeta * zeta);
  const auto x = [&](double t) { return std::exp(-zeta * wn * t) * std::sin(wd * t) / wd; };
  const auto xd = [&](double t) {
    return std::exp(-zeta * wn * t) * (std::cos(wd * t) - zeta * wn / wd * std::sin(wd * t));
  };
  const auto force = [&](double t) { return wn * wn * x(t) + 2 * zeta * wn * xd(t); };
  double lo = 1e-9, hi = 1e-9;
  while (force(hi) > 0.0) lo = hi, hi += 1e-3;  // first sign change
  for (int i = 0; i < 100; ++i) (force(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
  return -xd(0.5 * (lo + hi));
}

// The same in closed form: Schwager & Poeschel (2007), "Coefficient of restitution and
// linear-dashpot model revisited", Granular Matter 9:465 (underdamped; two branches at
// zeta = 1/sqrt(2)). The test checks it against the root above, so neither is taken on trust.
double restitution_closed_form(double zeta) {
  const double s = std::sqrt(1 - zeta * zeta), q = 2 * zeta * s;
  const double angle = zeta < 1 / std::sqrt(2.0) ? kPi - std::atan(q / (1 - 2 * zeta * zeta))
                                                 : std::atan(q / (2 * zeta * zeta - 1));
  return std::exp(-zeta / s * angle);
}

TEST(ContactValidation, BallReboundsWithTheRestitutionOfItsDamping) {
  const double k = 1e5, mass = 2.0, v0 = 2.0;
  for (double zeta : {0.05, 0.3, 0.8}) {
    const double e_root = restitution_by_root(zeta);
    ASSERT_NEAR(e_root, restitution_closed_form(zeta), 1e-9) << "the two analytic values disagree";
    const double c = 2 * zeta * std::sqrt(k * mass);
    const double e = -rebound_velocity(k, c, 0.0) / v0;
    // Integration with rtol 1e-10 across the contact onset and end kinks: 1e-6 relative.
    EXPECT_NEAR(e, e_root, 1e-6 * e_root) << "zeta = " << zeta;
  }
  EXPECT_NEAR(-rebound_velocity(k, 0.0, 0.0) / v0, 1.0, 1e-7);  // undamped: elastic
}

TEST(ContactValidation, HysteresisReturnsTheUnloadingLineEnergy) {
  // Linear loading k d to d_max = v0 sqrt(m / k), unloading on the line from (f d_max, 0) to
  // (d_max, k d_max): the work returned is (1 - f) k d_max^2 / 2, so e = sqrt(1 - f).
  const double k = 1e5, v0 = 2.0, f = 0.4;
  double d_max = 0.0;
  const double e = -rebound_velocity(k, 0.0, f, &d_max) / v0;
  EXPECT_NEAR(e, std::sqrt(1 - f), 1e-6);
  EXPECT_NEAR(d_max, v0 * std::sqrt(2.0 / k), 1e-8);
}

TEST(ContactValidation, PlaneMovingAtConstantSpeedHitsABodyAtRest) {
  // Seen from the plane (an inertial frame when it moves uniformly) the ball arrives at V, so it
  // leaves the plane at V (1 + e) in the lab: the intrusion enters the contact velocity.
  const double k = 1e5, mass = 2.0, zeta = 0.3, V = 1.5;
  model::Model spec;
  spec.gravity_I.setZero();
  spec.segments = {ball("ball", mass, Vec3::Zero(), Vec3::Zero())};
  model::Model m = model::build(spec);
  const double c = 2 * zeta * std::sqrt(k * mass);
  auto p = plane("wall", Vec3(0, 0, -0.06), Vec3::UnitZ(), {plane_segment(0, Vec3::Constant(0.05), k, c)});
  p.intrusion.x = {0.0, 1.0};
  p.intrusion.y = {0.0, V};  // along the normal (+z): toward the ball
  p.intrusion_dir_V = p.normal_V;
  m.contacts.planes = {p};
  model::finalize_elements(m);
  double v_end = 0.0;
  const auto r =
      sim::run(m, contact_options(0.05), [&](const model::State&, const model::Data& d) { v_end = d.seg[0].v_IG.z(); });
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_NEAR(v_end, V * (1 + restitution_by_root(zeta)), 1e-5 * V);
}

TEST(ContactValidation, RisingFloorCarriesABodyRestingOnIt) {
  // A 2 kg sphere (r = 0.05) resting on a floor (k = 1e5, critical damping) under gravity; the
  // floor rises 0.05 m between 0.1 s and 0.3 s. The floor moving uniformly is an inertial frame, so
  // the static penetration m g / k holds from 0.25 s to 0.3 s (over 33 time constants 1/wn after
  // the kink): z_G = z_floor(t) - r + m g / k. When the floor stops, the body flies on (about
  // V^2 / 2g = 3 mm), lands and settles again by the end (0.5 s).
  const double k = 1e5, mass = 2.0, r = 0.05, g = 9.80665;
  const double sag = mass * g / k;
  model::Model spec;
  spec.segments = {ball("ball", mass, Vec3(0, 0, 0.1 - r + sag), Vec3::Zero())};
  model::Model m = model::build(spec);
  const double c_critical = 2 * std::sqrt(k * mass);
  auto p = plane("floor", Vec3(0, 0, 0.1), -Vec3::UnitZ(), {plane_segment(0, Vec3::Constant(r), k, c_critical)});
  p.intrusion.x = {0.0, 0.1, 0.3};
  p.intrusion.y = {0.0, 0.0, 0.05};
  p.intrusion_dir_V = p.normal_V;  // toward the occupant: up
  m.contacts.planes = {p};
  model::finalize_elements(m);
  ASSERT_EQ(m.breakpoints, (std::vector<double>{0.0, 0.1, 0.3}));
  std::vector<std::pair<double, double>> z;  // (t, z_G)
  const auto res = sim::run(m, contact_options(0.5, 200.0), [&](const model::State& s, const model::Data& d) {
    z.emplace_back(s.t, d.seg[0].p_IG.z());
  });
  ASSERT_TRUE(res.completed()) << res.message;
  int checked = 0;
  for (const auto& [t, zg] : z) {
    if (t > 0.1 && (t < 0.25 || t > 0.3 + 1e-9)) continue;
    EXPECT_NEAR(zg, 0.1 - p.intrusion(t) - r + sag, 1e-7) << "t = " << t;
    ++checked;
  }
  EXPECT_EQ(checked, 21 + 11);
  EXPECT_NEAR(z.back().second, 0.05 - r + sag, 1e-7);
}

TEST(ContactValidation, DashHoldsABodyInADeceleratingVehicle) {
  // Vehicle at 10 m/s decelerating at 100 m/s^2; a 2 kg sphere against the dash (plane x = 0.1,
  // normal -x, vehicle axes) is held by N = m * 100 = 200 N once the critically damped transient
  // has gone: plane.dash.force.veh.x = -200 N, the penetration N / k.
  const double k = 1e5, mass = 2.0;
  model::Model spec;
  spec.gravity_I.setZero();
  spec.vehicle.v0 = Vec3(10, 0, 0);
  spec.vehicle.linear[0].x = {0.0, 1.0};
  spec.vehicle.linear[0].y = {-100.0, -100.0};
  spec.segments = {ball("ball", mass, Vec3(0.05, 0, 0), Vec3::Zero())};
  model::Model m = model::build(spec);
  const double c_critical = 2 * std::sqrt(k * mass);
  m.contacts.planes = {plane("dash", Vec3(0.1, 0, 0), -Vec3::UnitX(),
                    {plane_segment(0, Vec3::Constant(0.05), k, c_critical)})};
  model::finalize_elements(m);
  const int fx = element_channel(m, "plane.dash.force.veh.x"), pen = element_channel(m, "plane.dash.ball.penetration");
  double force = 0.0, depth = 0.0, x_rel = 0.0;
  const auto r = sim::run(m, contact_options(0.1, 100.0), [&](const model::State& s, const model::Data& d) {
    force = d.element_out[fx];
    depth = d.element_out[pen];
    x_rel = s.q[0];  // G relative to the vehicle origin, vehicle axes
  });
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_NEAR(force, -200.0, 1e-6);
  EXPECT_NEAR(depth, 200.0 / k, 1e-11);
  EXPECT_NEAR(x_rel, 0.05 + 200.0 / k, 1e-11);
}

// A spinning ellipsoid thrown at a tilted floor under gravity. Returns the mechanical energy
// (kinetic + gravity + elastic k d^2 / 2) at each output sample, and the largest kinetic energy.
std::vector<double> tumbling_energy(double c, double mu, double* scale) {
  const double k = 2e4;
  model::Model spec;
  spec.segments = {ball("egg", 1.5, Vec3(0, 0, 0), Vec3(1.0, 0.3, 1.5),
                        Quat(Eigen::AngleAxisd(0.6, Vec3(1, 2, 0).normalized())), Vec3(4, -6, 9))};
  model::Model m = model::build(spec);
  const Vec3 n = Vec3(0.3, 0.1, -1).normalized();
  m.contacts.planes = {plane("floor", Vec3(0, 0, 0.2), n, {plane_segment(0, Vec3(0.1, 0.07, 0.05), k, c, mu)})};
  model::finalize_elements(m);
  const int pen = element_channel(m, "plane.floor.egg.penetration");
  std::vector<double> energy;
  *scale = 0.0;
  const auto r = sim::run(m, contact_options(0.6, 2000.0), [&](const model::State&, const model::Data& d) {
    const double T = dynamics::kinetic_energy(m, d);
    *scale = std::max(*scale, T);
    energy.push_back(T + dynamics::potential_energy(m, d) + 0.5 * k * std::pow(d.element_out[pen], 2));
  });
  EXPECT_TRUE(r.completed()) << r.message;
  return energy;
}

TEST(ContactValidation, ElasticPlaneContactConservesEnergy) {
  // The normal force acts along n through the deepest point, so it is the gradient of k d^2 / 2
  // (docs/contact.md): a tumbling body bouncing without damping or friction keeps its energy.
  double scale = 0.0;
  const auto e = tumbling_energy(0.0, 0.0, &scale);
  ASSERT_GT(scale, 1.0);
  double worst = 0.0;
  for (double x : e) worst = std::max(worst, std::abs(x - e.front()));
  EXPECT_LT(worst, 1e-6 * scale);
}

// A sphere slides sideways onto a bounded panel, 5 mm below the panel's surface level (no gravity,
// no damping, no friction), is pushed off it and flies on past the panel. Its potential is s W(d)
// (forces/panel_edge.hpp; s written out here independently): with smooth edges kinetic + s W stays
// constant. With sharp edges the full force switches on at the edge and adds W = k d^2 / 2 at once.
double panel_crossing_energy_error(double edge_width, double* W_full) {
  const double k = 2e4, R = 0.05, depth = 0.005, half = 0.1;
  model::Model spec;
  spec.gravity_I.setZero();
  spec.segments = {ball("ball", 2.0, Vec3(-0.2, 0.01, 0.1 - R + depth), Vec3(1.0, 0.0, 0.0))};
  model::Model m = model::build(spec);
  m.contacts.planes = {plane("panel", Vec3(0, 0, 0.1), -Vec3::UnitZ(), {plane_segment(0, Vec3::Constant(R), k)})};
  m.contacts.planes[0].bounded = true;
  m.contacts.planes[0].axis_u_V = Vec3::UnitX();
  m.contacts.planes[0].axis_v_V = -Vec3::UnitY();
  m.contacts.planes[0].half_u = half;
  m.contacts.planes[0].half_v = half;
  m.contacts.planes[0].edge_width = edge_width;
  model::finalize_elements(m);
  const int pen = element_channel(m, "plane.panel.ball.penetration");
  const auto coverage = [&](double x) {
    if (!(edge_width > 0.0)) return std::abs(x) <= half ? 1.0 : 0.0;
    const double xi = std::clamp((std::abs(x) - half + edge_width / 2) / edge_width, 0.0, 1.0);
    return 1.0 - xi * xi * (3.0 - 2.0 * xi);
  };
  *W_full = 0.5 * k * depth * depth;
  std::vector<double> energy;
  bool crossed = false;
  const auto r = sim::run(m, contact_options(0.5, 4000.0), [&](const model::State&, const model::Data& d) {
    const Vec3 c = d.seg[0].p_IG;
    const double dp = d.element_out[pen];
    energy.push_back(dynamics::kinetic_energy(m, d) + coverage(c.x()) * coverage(c.y()) * 0.5 * k * dp * dp);
    crossed = crossed || c.x() > half + edge_width;
  });
  EXPECT_TRUE(r.completed()) << r.message;
  EXPECT_TRUE(crossed) << "the ball did not cross the panel";
  double worst = 0.0;
  for (double e : energy) worst = std::max(worst, std::abs(e - energy.front()));
  return worst;
}

TEST(ContactValidation, SmoothPanelEdgesConserveEnergy) {
  double W = 0.0;
  const double smooth = panel_crossing_energy_error(0.02, &W);
  EXPECT_LT(smooth, 1e-6 * W) << "smooth edges: energy error " << smooth << " J of W = " << W << " J";
  const double sharp = panel_crossing_energy_error(0.0, &W);
  EXPECT_GT(sharp, 0.5 * W) << "sharp edges should jump by about W";
}

TEST(ContactValidation, DampingAndFrictionNeverAddEnergy) {
  double scale = 0.0;
  const auto e = tumbling_energy(40.0, 0.6, &scale);
  ASSERT_GT(scale, 1.0);
  for (std::size_t i = 1; i < e.size(); ++i) EXPECT_LE(e[i], e[i - 1] + 1e-7 * scale) << "sample " << i;
  EXPECT_LT(e.back(), e.front() - 0.05 * scale) << "some energy must have been dissipated";
}

using test::Momentum;
using test::momentum;

// Two spinning free ellipsoids thrown at each other off-centre, no gravity.
void collide(double c, double mu, bool elastic_energy_check) {
  const double k = 5e4;
  model::Model spec;
  spec.gravity_I.setZero();
  const Quat qa(Eigen::AngleAxisd(0.4, Vec3::UnitZ())), qb(Eigen::AngleAxisd(-0.8, Vec3::UnitY()));
  spec.segments = {ball("a", 2.0, Vec3(0, 0, 0), Vec3(1.2, 0.1, 0), qa, Vec3(2, -3, 5)),
                   ball("b", 1.0, Vec3(0.3, 0.04, 0.03), Vec3(-1.0, 0, 0.2), qb, Vec3(-6, 1, 2))};
  model::Model m = model::build(spec);
  model::ContactPair pair;
  pair.name = "ab";
  pair.segment[0] = 0, pair.segment[1] = 1;
  pair.ellipsoid[0].semi_axes = Vec3(0.1, 0.06, 0.08);
  pair.ellipsoid[0].centre_K = Vec3(0.01, -0.01, 0.0);
  pair.ellipsoid[1].semi_axes = Vec3(0.05, 0.09, 0.07);
  pair.law.stiffness = k;
  pair.law.damping = c;
  pair.friction.mu = mu;
  m.contacts.pairs = {pair};
  model::finalize_elements(m);
  const int pen = element_channel(m, "contact.ab.penetration");
  std::vector<Momentum> h;
  std::vector<double> energy;
  double peak = 0.0;
  const auto r = sim::run(m, contact_options(0.2), [&](const model::State&, const model::Data& d) {
    h.push_back(momentum(m, d));
    energy.push_back(dynamics::kinetic_energy(m, d) + 0.5 * k * std::pow(d.element_out[pen], 2));
    peak = std::max(peak, d.element_out[pen]);
  });
  ASSERT_TRUE(r.completed()) << r.message;
  ASSERT_GT(peak, 0.003) << "the bodies must collide";
  // Scales: the bodies' momenta (sum of m |v|, ~3.4 kg m/s) and that times their 0.3 m distance.
  const double p_scale = 2.0 * 1.2 + 1.0 * 1.02, L_scale = 0.3 * p_scale;
  for (const Momentum& x : h) {
    EXPECT_LT((x.linear - h.front().linear).norm(), 1e-9 * p_scale);
    EXPECT_LT((x.angular - h.front().angular).norm(), 1e-9 * L_scale);
  }
  if (elastic_energy_check)
    for (double e : energy) EXPECT_NEAR(e, energy.front(), 1e-6 * energy.front());
  else
    EXPECT_LT(energy.back(), 0.99 * energy.front());
}

TEST(ContactValidation, ElasticPairConservesMomentumAndEnergy) { collide(0.0, 0.0, true); }

TEST(ContactValidation, DampedPairWithFrictionConservesMomentum) { collide(100.0, 0.5, false); }

}  // namespace
}  // namespace occusim
