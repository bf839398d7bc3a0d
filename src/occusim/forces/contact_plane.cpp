// Ellipsoid-plane contact (docs/contact.md, "Plane contact"): for each plane and each of its
// segments, the depth of the ellipsoid's deepest point behind the (possibly moving) plane (G3, G4),
// a normal force from the force law, and regularized Coulomb friction, both applied at the
// deepest point's projection onto the plane (G5). A bounded panel fades its force out across its
// edges (forces/panel_edge.hpp), with the edge force -W grad s through the ellipsoid's centre.
#include <cmath>

#include "occusim/forces/contact.hpp"
#include "occusim/forces/ellipsoid_geometry.hpp"
#include "occusim/forces/force_law.hpp"
#include "occusim/forces/panel_edge.hpp"

namespace occusim::forces {

namespace {

// The plane at time t, inertial components.
struct PlaneNow {
  Vec3 p_I;            // the plane point, displaced by the intrusion [m]
  Vec3 c_I;            // the rectangle centre (bounded planes), displaced by the intrusion [m]
  Vec3 n_I;            // unit normal, toward the occupant
  Vec3 u_I, v_I;       // rectangle axes (bounded planes)
  Vec3 v_intrusion_I;  // velocity of the intrusion relative to the vehicle [m/s]
};

PlaneNow plane_at(const model::ContactPlane& pl, const model::VehicleData& veh, double t) {
  PlaneNow p;
  const double shift = pl.intrusion.empty() ? 0.0 : pl.intrusion(t);
  const double rate = pl.intrusion.empty() ? 0.0 : pl.intrusion.slope(t);
  p.p_I = veh.p_IV + veh.R_IV * (pl.point_V + shift * pl.intrusion_dir_V);
  p.c_I = veh.p_IV + veh.R_IV * (pl.centre_V + shift * pl.intrusion_dir_V);
  p.n_I = veh.R_IV * pl.normal_V;
  p.u_I = veh.R_IV * pl.axis_u_V;
  p.v_I = veh.R_IV * pl.axis_v_V;
  p.v_intrusion_I = veh.R_IV * (rate * pl.intrusion_dir_V);
  return p;
}

// Velocity of the plane's material point at x: the vehicle's rigid motion plus the intrusion.
Vec3 plane_point_velocity(const PlaneNow& p, const model::VehicleData& veh, const Vec3& x) {
  return veh.v_IV + veh.w_IV.cross(x - veh.p_IV) + p.v_intrusion_I;
}

// The panel's coverage of the contact point x (inertial); full for an unbounded plane.
Coverage coverage_at(const model::ContactPlane& pl, const PlaneNow& p, const Vec3& x) {
  if (!pl.bounded) return {};
  return rectangle_coverage(x - p.c_I, p.u_I, p.v_I, pl.half_u, pl.half_v, pl.edge_width);
}

// The force of the plane on one segment (inertial), added to the segment's loads; writes the
// pair's channels and hysteresis rate.
Vec3 contact_force(const model::ContactPlane& pl, const PlaneNow& p, const model::PlaneSegment& ps,
                   const model::State& s, model::Data& d) {
  double* out = d.element_out.data() + ps.channel_offset;
  out[0] = out[1] = out[2] = 0.0;
  model::SegmentData& sd = d.seg[ps.segment];
  const Vec3 c_I = sd.p_IG + sd.R_IK * ps.ellipsoid.centre_K;
  // Bounding sphere: no point of the ellipsoid is farther than its largest semi-axis from c.
  if ((c_I - p.p_I).dot(p.n_I) >= ps.ellipsoid.bounding_radius()) return Vec3::Zero();
  const Ellipsoid e{c_I, sd.R_IK * ps.ellipsoid.semi_axes.asDiagonal()};
  const PlanePenetration pen = ellipsoid_plane(e, p.p_I, p.n_I);
  if (pen.depth <= 0.0) return Vec3::Zero();
  const Coverage cov = coverage_at(pl, p, pen.p_contact);
  if (!(cov.s > 0.0)) return Vec3::Zero();
  // Penetration rate = normal approach speed of the deepest body point relative to the plane
  // (envelope theorem on (G4); docs/contact.md).
  const Vec3 v_deep = body_point_velocity(sd, pen.p_deep) - plane_point_velocity(p, d.vehicle, pen.p_deep);
  const double rate = -v_deep.dot(p.n_I);
  const double d_max = ps.state >= 0 ? s.w[ps.state] : 0.0;
  const double normal = cov.s * normal_force(ps.law, pen.depth, rate, d_max);
  if (ps.state >= 0) d.wdot[ps.state] = max_deflection_rate(ps.law, pen.depth, rate, d_max);
  const Vec3 v_rel =
      body_point_velocity(sd, pen.p_contact) - plane_point_velocity(p, d.vehicle, pen.p_contact);
  const Vec3 f_friction = friction_force(ps.friction, normal, v_rel - v_rel.dot(p.n_I) * p.n_I);
  const Vec3 f_edge = pl.bounded ? Vec3(-ps.law.elastic_energy(pen.depth) * cov.grad)  // -W grad s (panel_edge.hpp)
                                 : Vec3::Zero();
  add_load(sd, pen.p_contact, normal * p.n_I + f_friction);
  add_load(sd, c_I, f_edge);
  const Vec3 f_I = normal * p.n_I + f_friction + f_edge;
  out[0] = pen.depth;
  out[1] = normal;
  out[2] = f_friction.norm();
  return f_I;
}

}  // namespace

void apply_plane_contacts(const model::Model& m, const model::State& s, model::Data& d) {
  for (const model::ContactPlane& pl : m.contacts.planes) {
    const PlaneNow p = plane_at(pl, d.vehicle, s.t);
    Vec3 f_total_I = Vec3::Zero();
    for (const model::PlaneSegment& ps : pl.segments) f_total_I += contact_force(pl, p, ps, s, d);
    const Vec3 f_total_V = d.vehicle.R_IV.transpose() * f_total_I;
    for (int i = 0; i < 3; ++i) d.element_out[pl.channel_offset + i] = f_total_V[i];
  }
}

}  // namespace occusim::forces
