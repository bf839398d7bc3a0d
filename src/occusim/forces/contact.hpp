// Loads of the intrusion planes and segment-to-segment contact pairs (see model/contact.hpp;
// equations in docs/contact.md).
#pragma once
#include "occusim/forces/elements.hpp"
#include "occusim/model/data.hpp"
#include "occusim/model/model.hpp"
#include "occusim/model/state.hpp"

namespace occusim::forces {

// apply_contacts (forces/elements.hpp) adds the loads of every plane and every contact pair
// (apply_plane_contacts, then apply_pair_contacts) to d.seg[k].F / .M, writes their channels into
// d.element_out and the rates of their hysteresis states into d.wdot. Requires kinematics().
// Allocates nothing.

// Ellipsoid-plane contacts (forces/contact_plane.cpp).
void apply_plane_contacts(const model::Model& m, const model::State& s, model::Data& d);
// Ellipsoid-ellipsoid contacts (forces/contact_pair.cpp).
void apply_pair_contacts(const model::Model& m, const model::State& s, model::Data& d);

// Velocity of the body point at p_IP of a segment (inertial): v_IG + w_IK x (p_IP - p_IG).
inline Vec3 body_point_velocity(const model::SegmentData& sd, const Vec3& p_IP) {
  return sd.v_IG + sd.w_IK.cross(p_IP - sd.p_IG);
}

// Adds force f_I acting at p_IP to a segment: F += f, M += (p_IP - p_IG) x f.
inline void add_load(model::SegmentData& sd, const Vec3& p_IP, const Vec3& f_I) {
  sd.F += f_I;
  sd.M += (p_IP - sd.p_IG).cross(f_I);
}

}  // namespace occusim::forces
