// Every output sample is finite, or the run stops (issue 18, item 5): a belt anchor at 1e308 gave
// inf and nan columns in a run marked complete. The check reads what sim::sample() turns into
// channels (sim/channels.cpp): the vehicle's motion, each segment's pose, velocities and
// accelerations, the joint loads and the force elements' channels.
#include <string>

#include "occusim/sim/system.hpp"

namespace occusim::sim {

namespace {
bool finite3(const Vec3& v) { return v.allFinite(); }

// The first quantity of segment k that is not finite, as its channel's name prefix, or "".
std::string non_finite_segment_channel(const model::Model& m, const model::Data& d, std::size_t k) {
  const model::SegmentData& sd = d.seg[k];
  const std::string& seg = m.segments[k].name;
  if (!finite3(sd.p_IG)) return seg + ".cg.pos";
  if (!finite3(sd.v_IG)) return seg + ".cg.vel";
  if (!finite3(sd.a_IG)) return seg + ".cg.acc";
  if (!sd.R_IK.allFinite()) return seg + ".angle";
  if (!finite3(sd.w_IK)) return seg + ".angvel";
  if (!finite3(sd.alpha_IK)) return seg + ".angacc";
  const std::string& joint = m.segments[k].joint_name;
  if (k < d.joint_force.size() && !finite3(d.joint_force[k])) return joint + ".load.force";
  if (k < d.joint_moment.size() && !finite3(d.joint_moment[k])) return joint + ".load.moment";
  return "";
}
}  // namespace

std::string non_finite_output(const model::Model& m, const model::Data& d) {
  const model::VehicleData& v = d.vehicle;
  // The prescribed vehicle motion first (a pulse value overflowing), then the elements.
  if (!finite3(v.p_IV) || !finite3(v.v_IV) || !finite3(v.a_IV) || !v.R_IV.allFinite() || !finite3(v.w_IV) ||
      !finite3(v.alpha_IV))
    return "vehicle";
  // The force elements first: a broken element (the usual cause) breaks the accelerations too.
  for (std::size_t i = 0; i < m.element_channels.size() && static_cast<Eigen::Index>(i) < d.element_out.size(); ++i)
    if (!std::isfinite(d.element_out[static_cast<Eigen::Index>(i)])) return m.element_channels[i].name;
  for (std::size_t k = 0; k < m.segments.size(); ++k)
    if (std::string c = non_finite_segment_channel(m, d, k); !c.empty()) return c;
  return "";
}

}  // namespace occusim::sim
