// Loads of the joint restraints (see model/joint_restraint.hpp; equations in docs/joint-restraints.md).
#pragma once
#include "occusim/math/types.hpp"
#include "occusim/math/units.hpp"
#include "occusim/forces/elements.hpp"
#include "occusim/model/data.hpp"
#include "occusim/model/model.hpp"
#include "occusim/model/state.hpp"

namespace occusim::forces {

// Adds the loads to d.seg[k].M (couples: +T on the child, -T on the parent), writes the element's
// channels into d.element_out. No internal states. Requires kinematics(). Allocates nothing.
// (apply_joint_restraints(m, s, d) is declared by the element list in forces/elements.hpp.)

// The couple [N m, inertial components] restraint e applies to its segment (its parent gets the
// negative): what a load cell across that joint reads besides the constraint load (joint_loads.hpp).
Vec3 joint_restraint_couple(const model::Model& m, const model::State& s, const model::Data& d,
                            const model::JointRestraint& e);

// Elastic energy [J] stored in all joint restraints (elastic parts and stops; the potential whose
// negative gradient the elastic torques are). Requires kinematics().
double joint_restraint_energy(const model::Model& m, const model::State& s, const model::Data& d);

// Generalized torques tau [N m] on restraint e's angles (unused axes 0) that hold segment e.segment
// and everything it carries in static equilibrium against gravity at the current pose, all other
// joints locked (virtual work; derivation in joint_restraint_hold.cpp). Not for a free joint (its
// translations). Requires kinematics(). Allocates (load-time use: `neutral_deg: hold`).
Vec3 gravity_holding_torque(const model::Model& m, const model::Data& d, const model::JointRestraint& e);

// Swing-twist decomposition of a relative rotation R_PK (child axes -> parent components):
//   R_PK = R_swing R_z(twist); swing rotation vector s = theta n in parent axes, n_z = 0;
//   angle = (flexion = s_y, lateral = s_x, twist) [rad], twist in (-pi, pi];
//   J: angle rates from the relative angular velocity w_rel_P = R_IP^T (w_IK - w_IP) (parent
//   components), d(angle)/dt = J w_rel_P. A generalized torque tau on the angles is the couple
//   T_P = J^T tau (then T . w_rel = tau . d(angle)/dt: the torque does work against the angles' rates).
// Singular only at theta = 180 deg (child z opposite the parent's z): past a swing of 175 deg, J is
// evaluated with the swing scale factors of 175 deg (bounded, but no longer the exact rate there).
struct RotationAngles {
  Vec3 angle = Vec3::Zero();
  Mat3 J = Mat3::Identity();
};
RotationAngles swing_twist(const Mat3& R_PK);
inline constexpr double kSwingGuard = 175.0 * units::kRadPerDeg;  // [rad] see above

// Cardan angles R_PK = R_y(flexion) R_x(lateral) R_z(twist) (forces/cardan_angles.cpp), with the same
// rate matrix J (d(angle)/dt = J w_rel_P). Singular at lateral = +-90 deg: beyond kCardanGuard, J is
// evaluated at kCardanGuard (bounded, not the exact rate there).
RotationAngles cardan_yxz(const Mat3& R_PK);
inline constexpr double kCardanGuard = 85.0 * units::kRadPerDeg;  // [rad]
// The angles of R_PK in decomposition `angles` (swing-twist or Cardan; not Coordinates).
RotationAngles rotation_angles(model::RestraintAngles angles, const Mat3& R_PK);

// Swing angle theta [rad, 0..pi] of a swing-twist restraint e (the angle between the child's z axis
// and the parent's), 0 for other angles. Requires kinematics().
double restraint_swing(const model::Model& m, const model::Data& d, const model::JointRestraint& e);
// Lateral angle [rad] of a Cardan restraint (its singularity is at +-90 deg), 0 for other angles.
// Requires kinematics().
double restraint_cardan_lateral(const model::Model& m, const model::Data& d, const model::JointRestraint& e);

// Generalized torque [N m] of one axis at angle a [rad] and rate a_rate [rad/s] (model/joint_restraint.hpp:
// tau = -E(a - neutral) - S(a) - damping a_rate - F(a_rate)), and its elastic part -E - S alone.
double axis_torque(const model::RestraintAxis& ax, double a, double a_rate);
double axis_elastic_torque(const model::RestraintAxis& ax, double a);
// Potential energy [J] of one axis: V(a) with -dV/da = axis_elastic_torque(a), V(neutral) = 0 without stops.
double axis_energy(const model::RestraintAxis& ax, double a);

}  // namespace occusim::forces
