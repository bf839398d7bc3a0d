// A point fixed on a segment or in the vehicle, where a belt or a spring attaches: its position and
// velocity in R, inertial axes (requires kinematics):
//   segment point: p = p_IG + R_IK p_K,  v = v_IG + w_IK x (p - p_IG)   (p_K from G_k, segment axes)
//   vehicle point: p = p_IV + R_IV p_V,  v = v_IV + w_IV x (p - p_IV)   (p_V from the vehicle origin)
#pragma once
#include "occusim/math/types.hpp"
#include "occusim/model/data.hpp"

namespace occusim::forces {

struct PointMotion {
  Vec3 p, v;
};

// segment: the segment's index, or -1 for a point fixed in the vehicle.
inline Vec3 attachment_position(int segment, const Vec3& p, const model::Data& d) {
  if (segment >= 0) {
    const auto& sd = d.seg[static_cast<std::size_t>(segment)];
    return sd.p_IG + sd.R_IK * p;
  }
  return d.vehicle.p_IV + d.vehicle.R_IV * p;
}

inline PointMotion attachment_motion(int segment, const Vec3& p_local, const model::Data& d) {
  const Vec3 p = attachment_position(segment, p_local, d);
  if (segment >= 0) {
    const auto& sd = d.seg[static_cast<std::size_t>(segment)];
    return {p, sd.v_IG + sd.w_IK.cross(p - sd.p_IG)};
  }
  const auto& veh = d.vehicle;
  return {p, veh.v_IV + veh.w_IV.cross(p - veh.p_IV)};
}

}  // namespace occusim::forces
