// Spring-dampers between two points (model/spring.hpp, docs/springs.md, Eq. S1).
#include "occusim/forces/spring.hpp"

#include <algorithm>

#include "occusim/forces/attachment.hpp"
#include "occusim/forces/contact.hpp"

namespace occusim::forces {

namespace {

// Below this the spring has no direction and carries no force [m].
constexpr double kMinSpringLength = 1e-12;

PointMotion end_motion(const model::SpringEnd& e, const model::Data& d) { return attachment_motion(e.segment, e.p, d); }

// The axial force T of (S1) [N], tension positive, at length L and rate L_dot.
double axial_force(const model::Spring& s, double L, double L_dot) {
  const double T = s.stiffness * (L - s.length) + s.damping * L_dot;
  if (!s.tension_only) return T;
  return L > s.length ? std::max(0.0, T) : 0.0;
}

void apply_spring(const model::Spring& s, model::Data& d) {
  const PointMotion a = end_motion(s.end[0], d), b = end_motion(s.end[1], d);
  const Vec3 r = b.p - a.p;
  const double L = r.norm();
  const Vec3 u = L > kMinSpringLength ? Vec3(r / L) : Vec3::Zero();
  const double T = axial_force(s, L, u.dot(b.v - a.v));
  const Vec3 f_a = T * u;  // on end a, towards b when in tension; end b gets -f_a
  if (s.end[0].on_body()) add_load(d.seg[static_cast<std::size_t>(s.end[0].segment)], a.p, f_a);
  if (s.end[1].on_body()) add_load(d.seg[static_cast<std::size_t>(s.end[1].segment)], b.p, -f_a);
  d.element_out[s.channels.length] = L;
  d.element_out[s.channels.force] = T;
  d.element_out.segment<3>(s.channels.force_on_from) = d.vehicle.R_IV.transpose() * f_a;
}

}  // namespace

void apply_springs(const model::Model& m, const model::State&, model::Data& d) {
  for (const model::Spring& s : m.springs) apply_spring(s, d);
}

double spring_energy(const model::Model& m, const model::Data& d) {
  double V = 0.0;
  for (const model::Spring& s : m.springs) {
    const double stretch = (end_motion(s.end[1], d).p - end_motion(s.end[0], d).p).norm() - s.length;
    if (!s.tension_only || stretch > 0.0) V += 0.5 * s.stiffness * stretch * stretch;
  }
  return V;
}

// Passive, but its free length is given, not fitted: a spring may start stretched, holding
// spring_energy at t = 0, which it may give to the occupant.
ActiveEnergy active_energy_springs(const model::Model& m, const model::Data& d) { return {spring_energy(m, d), 0.0}; }
// Nothing to fit: the free length is given.
void fit_springs(model::Model&, const model::Data&, std::vector<FitProblem>&) {}

}  // namespace occusim::forces
