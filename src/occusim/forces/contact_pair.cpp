// Ellipsoid-ellipsoid contact of named segment pairs (docs/contact.md, "Pair contact"): the
// penetration depth along the common normal u* (G6, G7), a normal force from the force law and
// regularized Coulomb friction; equal and opposite forces at one point p_contact on the common
// normal line, so that linear and angular momentum are both balanced (Newton's third law with
// collinear forces).
#include "occusim/forces/contact.hpp"
#include "occusim/forces/ellipsoid_geometry.hpp"
#include "occusim/forces/force_law.hpp"

namespace occusim::forces {

namespace {

void apply_pair(const model::ContactPair& c, const model::State& s, model::Data& d) {
  double* out = d.element_out.data() + c.channel_offset;
  out[0] = out[1] = out[2] = 0.0;
  model::SegmentData& s1 = d.seg[c.segment[0]];
  model::SegmentData& s2 = d.seg[c.segment[1]];
  const Ellipsoid e1 = ellipsoid_in_world(c.ellipsoid[0], s1.R_IK, s1.p_IG);
  const Ellipsoid e2 = ellipsoid_in_world(c.ellipsoid[1], s2.R_IK, s2.p_IG);
  // Bounding spheres first: most pairs are far apart most of the time.
  const double reach = c.ellipsoid[0].bounding_radius() + c.ellipsoid[1].bounding_radius();
  if ((e2.c - e1.c).squaredNorm() >= reach * reach) return;
  const PairPenetration pen = ellipsoid_ellipsoid(e1, e2);
  if (pen.depth <= 0.0) return;
  const Vec3& u = pen.normal;  // from segment 1 toward segment 2
  // Penetration rate: d/dt of (G6) at fixed u* (envelope theorem) = approach speed of the two
  // deepest body points along u*.
  const double rate = (body_point_velocity(s1, pen.p1) - body_point_velocity(s2, pen.p2)).dot(u);
  const double d_max = c.state >= 0 ? s.w[c.state] : 0.0;
  const double normal = normal_force(c.law, pen.depth, rate, d_max);
  if (c.state >= 0) d.wdot[c.state] = max_deflection_rate(c.law, pen.depth, rate, d_max);
  // Sliding velocity of segment 2 relative to segment 1 at the contact point, tangential part.
  const Vec3 v_21 = body_point_velocity(s2, pen.p_contact) - body_point_velocity(s1, pen.p_contact);
  const Vec3 f_friction = friction_force(c.friction, normal, v_21 - v_21.dot(u) * u);
  const Vec3 f_on_2 = normal * u + f_friction;
  add_load(s2, pen.p_contact, f_on_2);
  add_load(s1, pen.p_contact, -f_on_2);
  out[0] = pen.depth;
  out[1] = normal;
  out[2] = f_friction.norm();
}

}  // namespace

void apply_pair_contacts(const model::Model& m, const model::State& s, model::Data& d) {
  for (const model::ContactPair& c : m.contacts.pairs) apply_pair(c, s, d);
}

}  // namespace occusim::forces
