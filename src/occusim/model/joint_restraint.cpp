#include "occusim/model/joint_restraint.hpp"

#include "occusim/model/model.hpp"

namespace occusim::model {

int restraint_axis_count(RestraintAngles angles, JointType joint) {
  if (angles != RestraintAngles::Coordinates) return 3;
  switch (joint) {
    case JointType::Bryant: return 3;
    case JointType::Universal: return 2;
    case JointType::Revolute: return 1;
    default: return 0;  // free, ball, fixed: no coordinates that are angles
  }
}

const char* restraint_axis_name(RestraintAngles angles, JointType joint, int i) {
  static const char* swing_twist[] = {"flexion", "lateral", "twist"};
  static const char* bryant[] = {"alpha", "beta", "gamma"};
  static const char* universal[] = {"angle1", "angle2"};
  if (i < 0 || i >= restraint_axis_count(angles, joint)) return "";
  if (angles != RestraintAngles::Coordinates) return swing_twist[i];  // swing-twist or Cardan
  if (joint == JointType::Bryant) return bryant[i];
  if (joint == JointType::Universal) return universal[i];
  return "angle";
}

void register_joint_restraints(Model& m) {
  for (JointRestraint& e : m.joint_restraints) {
    const int index = static_cast<int>(&e - m.joint_restraints.data());
    e.channel_offset = static_cast<int>(m.element_channels.size());
    e.state_offset = m.nw;  // no internal states
    const JointType joint = m.segments.at(static_cast<std::size_t>(e.segment)).joint;
    const std::string prefix = "joint_restraint." + e.name + ".";
    for (int i = 0; i < e.n_axes; ++i) {
      const std::string axis = restraint_axis_name(e.angles, joint, i);
      m.element_channels.push_back({prefix + axis + ".angle", "deg", {}, index});
      m.element_channels.push_back({prefix + axis + ".torque", "N m", {}, index});
    }
  }
}

}  // namespace occusim::model
