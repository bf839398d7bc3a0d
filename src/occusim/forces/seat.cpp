// Seat support springs (model/seat.hpp, docs/seat.md).
//
// For a site P fixed on segment k (point_G from G_k, segment axes) and a surface with point C and
// unit outward normal n (vehicle axes):
//   p_IP = p_IG + R_IK point_G,  v_IP = v_IG + w_IK x (p_IP - p_IG)                 (rigid body)
//   r_V = R_IV^T (p_IP - p_IV),  v_rel_V = R_IV^T (v_IP - v_IV - w_IV x (p_IP - p_IV))
//        (position and velocity of P relative to the vehicle frame, vehicle axes)
//   d = (C - r_V) . n           deflection (penetration along n; C and n are fixed in the vehicle)
//   d_rate = -v_rel_V . n
//   v_t = v_rel_V + d_rate n    sliding velocity along the surface
// In contact (d > 0 and P over the surface's rectangle, if bounded, with coverage s > 0; s = 1
// unbounded, forces/panel_edge.hpp):
//   N = s forces::normal_force(law, d, d_rate, d_max) >= 0,  f_t = forces::friction_force(mu, N, v_t)
//       or, with stick_stiffness k_t > 0, forces::stick_slip_friction(z, v_t, mu N, k_t, c_t) (state z),
//   f_e = -W(d) grad s  (the edge force of the potential s W(d); W = law.elastic_energy)
//   F_V = N n + f_t + f_e  (force on the occupant at P, vehicle axes), F = R_IV F_V,
//   seed Eq. 18 resultants: F_k += F, M_k += (p_IP - p_IG) x F.
// The seat is fixed to the vehicle, whose motion is prescribed: no reaction is needed.
#include "occusim/forces/seat.hpp"
#include "occusim/forces/elements.hpp"

#include "occusim/forces/force_law.hpp"
#include "occusim/forces/panel_edge.hpp"

namespace occusim::forces {

namespace {

struct SiteContact {
  double deflection = 0.0;       // d > 0 in contact [m]
  double normal = 0.0;           // N [N]
  Vec3 friction_V = Vec3::Zero();  // f_t, vehicle axes [N]
  Vec3 edge_V = Vec3::Zero();      // f_e, vehicle axes [N]
  double d_max_rate = 0.0;       // rate of the hysteresis state [m/s]
  Vec3 z_rate_V = Vec3::Zero();    // rate of the stick-slip bristle state [m/s]
};

// The bristle state z of a stick-slip spring (vehicle axes), zero for one without.
Vec3 bristle(const model::SeatSpring& sp, const model::State& s) {
  return sp.stick_state >= 0 ? Vec3(s.w.segment<3>(sp.stick_state)) : Vec3::Zero();
}

// The contact of one spring, from its site's position and velocity relative to the vehicle.
SiteContact contact(const model::SeatSpring& sp, const model::SeatSurface& surf, const Vec3& r_V,
                    const Vec3& v_rel_V, double d_max, const Vec3& z_V) {
  SiteContact c;
  const auto no_contact = [&] {  // out of contact (limit 0) the bristle relaxes
    if (sp.sticks()) c.z_rate_V = stick_slip_friction(z_V, v_rel_V, 0.0, sp.stick_stiffness, sp.stick_damping).z_rate;
    return c;
  };
  const double d = (surf.point_V - r_V).dot(surf.normal_V);
  if (!(d > 0.0)) return no_contact();
  const Coverage cov = surf.bounded ? rectangle_coverage(r_V - surf.centre_V, surf.axis_u_V, surf.axis_v_V,
                                                         surf.half_u, surf.half_v, surf.edge_width)
                                    : Coverage{};
  if (!(cov.s > 0.0)) return no_contact();
  const double d_rate = -v_rel_V.dot(surf.normal_V);
  const Vec3 v_t_V = v_rel_V + d_rate * surf.normal_V;
  c.deflection = d;
  c.normal = cov.s * normal_force(sp.law, d, d_rate, d_max);
  if (surf.bounded) c.edge_V = -sp.law.elastic_energy(d) * cov.grad;  // zero gradient when unbounded
  if (sp.sticks()) {
    const StickSlip f = stick_slip_friction(z_V, v_t_V, sp.friction.mu * c.normal, sp.stick_stiffness,
                                              sp.stick_damping);
    c.friction_V = f.force;
    c.z_rate_V = f.z_rate;
  } else {
    c.friction_V = friction_force(sp.friction, c.normal, v_t_V);
  }
  c.d_max_rate = max_deflection_rate(sp.law, d, d_rate, d_max);
  return c;
}

}  // namespace

// Passive: springs on surfaces fixed in the vehicle.
ActiveEnergy active_energy_seat(const model::Model&, const model::Data&) { return {}; }
void fit_seat(model::Model&, const model::Data&, std::vector<FitProblem>&) {}  // no derived constants

void apply_seat(const model::Model& m, const model::State& s, model::Data& d) {
  const model::VehicleData& veh = d.vehicle;
  const Mat3 R_VI = veh.R_IV.transpose();
  for (const model::SeatSurface& surf : m.seat.surfaces) d.element_out.segment<3>(surf.channel_offset).setZero();
  for (const model::SeatSpring& sp : m.seat.springs) {
    model::SegmentData& sd = d.seg[sp.segment];
    const model::SeatSurface& surf = m.seat.surfaces[sp.surface];
    const Vec3 r_GP = sd.R_IK * sp.point_G;  // P from G_k, inertial axes
    const Vec3 r_VP = sd.p_IG + r_GP - veh.p_IV;  // P from the vehicle origin, inertial axes
    const Vec3 v_IP = sd.v_IG + sd.w_IK.cross(r_GP);
    const Vec3 r_V = R_VI * r_VP;
    const Vec3 v_rel_V = R_VI * (v_IP - veh.v_IV - veh.w_IV.cross(r_VP));
    const bool hysteresis = sp.state_offset >= 0;
    const SiteContact c = contact(sp, surf, r_V, v_rel_V, hysteresis ? s.w[sp.state_offset] : 0.0, bristle(sp, s));
    if (hysteresis) d.wdot[sp.state_offset] = c.d_max_rate;
    if (sp.stick_state >= 0) d.wdot.segment<3>(sp.stick_state) = c.z_rate_V;

    const Vec3 F_V = c.normal * surf.normal_V + c.friction_V + c.edge_V;
    const Vec3 F = veh.R_IV * F_V;
    sd.F += F;
    sd.M += r_GP.cross(F);
    d.element_out[sp.channel_offset + 0] = c.deflection;
    d.element_out[sp.channel_offset + 1] = c.normal;
    d.element_out[sp.channel_offset + 2] = c.friction_V.norm();
    d.element_out.segment<3>(surf.channel_offset) += F_V;
  }
}

}  // namespace occusim::forces
