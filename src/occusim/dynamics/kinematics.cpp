#include "occusim/dynamics/kinematics.hpp"

#include <stdexcept>

#include "occusim/dynamics/joint.hpp"
#include "occusim/math/rotations.hpp"

namespace occusim::dynamics {

using model::Data;
using model::JointType;
using model::Model;
using model::Segment;
using model::SegmentData;
using model::State;

void vehicle_kinematics(const Model& m, const State& s, Data& d) {
  const auto& pulse = m.vehicle;
  model::VehicleData& v = d.vehicle;
  Vec3 a_V, alpha_V;  // prescribed accelerations, vehicle axes
  for (int i = 0; i < 3; ++i) {
    a_V[i] = pulse.linear[i](s.t);
    alpha_V[i] = pulse.angular[i](s.t);
  }
  v.R_IV = s.vehicle.q_IV.normalized().toRotationMatrix();
  v.p_IV = s.vehicle.p_IV;
  v.v_IV = s.vehicle.v_IV;
  v.a_IV = pulse.linear_inertial ? a_V : Vec3(v.R_IV * a_V);  // a_V: table values, in the table's axes
  v.w_IV = v.R_IV * s.vehicle.w_V;
  // d/dt (R w_V) = R (d w_V/dt) + w x w = R alpha_V: body-axis rates of w equal its inertial ones.
  v.alpha_IV = v.R_IV * alpha_V;
}

namespace {

// Pose, joint subspace and velocity of one segment from its parent's (seed Eqs. 9, 14).
void segment_kinematics(const Model& m, const State& s, Data& d, std::size_t k) {
  const Segment& seg = m.segments[k];
  SegmentData& sd = d.seg[k];
  const double* q = s.q.data() + seg.q_index;
  const double* u = s.u.data() + seg.v_index;
  const bool root = seg.parent < 0;
  JointFrames f;
  f.R_IP = root ? d.vehicle.R_IV : d.seg[seg.parent].R_IK;
  f.w_IP = root ? d.vehicle.w_IV : d.seg[seg.parent].w_IK;
  const Vec3 p_IOP = root ? d.vehicle.p_IV : d.seg[seg.parent].p_IO;
  const Vec3 v_IOP = root ? d.vehicle.v_IV : d.seg[seg.parent].v_IO;

  Vec3 xi = seg.xi;  // a free joint's translation adds to xi, in vehicle axes
  if (seg.joint == JointType::Free) xi += Vec3(q[0], q[1], q[2]);
  const Vec3 xi_I = f.R_IP * xi;
  f.R_IK = f.R_IP * joint_rotation(seg, q);  // seed Eq. (5): SOK = SOJ SJK
  joint_subspace(seg, q, f, sd.H, sd.T);
  const Eigen::Map<const VecX> u_joint(u, seg.nv);

  sd.R_IK = f.R_IK;
  sd.p_IO = p_IOP + xi_I;
  sd.w_IK = f.w_IP;  // seed Eq. (9)
  sd.v_IO = v_IOP + f.w_IP.cross(xi_I);
  if (seg.nv > 0) {  // a fixed joint's H and T have no columns: Eigen's product would offset a null pointer
    sd.w_IK += sd.H * u_joint;
    sd.v_IO += sd.T * u_joint;
  }
  const Vec3 r_I = sd.R_IK * seg.r;
  sd.p_IG = sd.p_IO + r_I;  // seed Eq. (14)
  sd.v_IG = sd.v_IO + sd.w_IK.cross(r_I);
  joint_subspace_dot(seg, q, u, f, sd.w_IK, sd.H, sd.T, sd.Hdot, sd.Tdot);
}

}  // namespace

void kinematics(const Model& m, const State& s, Data& d) {
  if (!d.fits(m)) throw std::logic_error("kinematics: Data does not fit Model");
  for (std::size_t k = 0; k < m.segments.size(); ++k) segment_kinematics(m, s, d, k);
}

void calc_qdot(const Model& m, const State& s, Data& d) {
  for (const Segment& seg : m.segments) {
    const double* q = s.q.data() + seg.q_index;
    const double* u = s.u.data() + seg.v_index;
    double* qd = d.qdot.data() + seg.q_index;
    switch (seg.joint) {
      case JointType::Free: {
        for (int i = 0; i < 3; ++i) qd[i] = u[i];
        const Eigen::Vector4d dq = math::quat_derivative_body(Quat(q[3], q[4], q[5], q[6]), Vec3(u[3], u[4], u[5]));
        for (int i = 0; i < 4; ++i) qd[3 + i] = dq[i];
        break;
      }
      case JointType::Ball: {
        const Eigen::Vector4d dq = math::quat_derivative_body(Quat(q[0], q[1], q[2], q[3]), Vec3(u[0], u[1], u[2]));
        for (int i = 0; i < 4; ++i) qd[i] = dq[i];
        break;
      }
      default:  // bryant, revolute, universal: speeds are the coordinate rates
        for (int i = 0; i < seg.nv; ++i) qd[i] = u[i];
    }
  }
}

void calc_accelerations(const Model& m, Data& d) {
  if (!d.kane_allocated)  // it reads kane()'s partial velocities and remainders
    throw std::logic_error("calc_accelerations: needs partial_velocities() and kane() first");
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    const Segment& seg = m.segments[k];
    SegmentData& sd = d.seg[k];
    for (std::size_t i = 0; i < seg.support.size(); ++i) sd.u_support[i] = d.udot[seg.support[i]];
    sd.alpha_IK = sd.alpha_rem + sd.w_partial * sd.u_support;  // seed Eq. (13)
    sd.a_IG = sd.a_rem + sd.v_partial * sd.u_support;          // seed Eq. (16)
    const Vec3 r_I = sd.p_IG - sd.p_IO;
    sd.a_IO = sd.a_IG - sd.alpha_IK.cross(r_I) - sd.w_IK.cross(sd.w_IK.cross(r_I));
  }
}

double kinetic_energy(const Model& m, const Data& d) {
  double T = 0.0;
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    const SegmentData& sd = d.seg[k];
    const Vec3 w_K = sd.R_IK.transpose() * sd.w_IK;
    T += 0.5 * m.segments[k].mass * sd.v_IG.squaredNorm() + 0.5 * w_K.dot(m.segments[k].inertia_G * w_K);
  }
  return T;
}

double potential_energy(const Model& m, const Data& d) {
  double V = 0.0;
  for (std::size_t k = 0; k < m.segments.size(); ++k)
    V -= m.segments[k].mass * m.gravity_I.dot(d.seg[k].p_IG);
  return V;
}

}  // namespace occusim::dynamics
