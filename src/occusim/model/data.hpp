// Data: every cache and scratch buffer of the algorithms, sized once per Model (docs/architecture.md decision 1).
// A dynamics evaluation allocates nothing (once the Kane buffers are sized, below); each algorithm
// checks fits() first.
// All vectors are in inertial (R) components unless the name says otherwise.
// Stage: "kin" = filled by kinematics(), "kane" = by kane(), "force" = by the force elements.
// The "kane" buffers (the partial velocities over each segment's chain and the dense nv x nv a_pq
// and its factor) are sized by allocate_kane() on the first evaluation of Kane's equations, not
// by the constructor: the articulated-body path, the default, needs none of them, and for a large
// model they are most of the memory (10,000 segments: 3 x 3 GB; issue 18, item 10).
#pragma once
#include <optional>
#include <vector>

#include <Eigen/Cholesky>

#include "occusim/math/types.hpp"
#include "occusim/model/model.hpp"

namespace occusim::model {

struct SegmentData {
  // kin: pose and velocity
  Mat3 R_IK;        // seed SOK: segment axes -> inertial components
  Vec3 p_IO;        // reference point O_k (the joint with the parent) in R [m]
  Vec3 p_IG;        // mass centre G_k in R [m]
  Vec3 w_IK;        // angular velocity of B_k in R [rad/s]
  Vec3 v_IO;        // velocity of O_k in R [m/s]
  Vec3 v_IG;        // velocity of G_k in R [m/s]
  // kin: motion subspace of this segment's own joint (seed Eq. 10/12 columns)
  Mat3X H;          // partial angular velocities of the joint's speeds (3 x nv_joint)
  Mat3X Hdot;       // d/dt of H in R (3 x nv_joint)
  Mat3X T;          // partial velocities of O_k from translational speeds (3 x nv_joint; free joint only)
  Mat3X Tdot;       // d/dt of T in R
  // kane: partial (angular) velocities over the segment's supporting speeds (3 x support size;
  // 0 columns until allocate_kane())
  Mat3X w_partial;       // seed w_kp (Eq. 11/12)
  Mat3X v_partial;       // seed v_kp (Eq. 15), of G_k
  Mat3X w_partial_dot;   // d/dt of w_kp
  Mat3X v_partial_dot;   // d/dt of v_kp
  VecX u_support;        // scratch: the speeds u_p of `support` (support size)
  Mat3X IW;              // scratch: inertia (R axes) times w_partial (3 x support size)
  Vec3 alpha_rem;   // angular acceleration of B_k with udot = 0 [rad/s^2]
  Vec3 a_rem;       // acceleration of G_k with udot = 0 [m/s^2]
  // force: resultant applied force through G_k and couple, inertial axes (seed Eq. 18: F_k, M_k)
  Vec3 F;           // [N]
  Vec3 M;           // [N m]
  // after accelerations are known (calc_accelerations or body_accelerations)
  Vec3 alpha_IK;    // angular acceleration in R [rad/s^2]
  Vec3 a_IG;        // acceleration of G_k in R [m/s^2]
  Vec3 a_IO;        // acceleration of O_k in R [m/s^2]
};

// Scratch of the articulated-body algorithm (dynamics/aba.hpp), spatial vectors about O*.
struct AbaSegment {
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Mat6N = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;        // 6 x nv_joint
  using MatNN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using VecN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  Mat6N S;        // motion subspace of the joint (6 x nv_joint)
  Vec6 v;         // spatial velocity of the segment
  Vec6 c;         // velocity-product acceleration Sdot u of the joint
  Vec6 a;         // spatial acceleration of the segment
  Mat6 IA;        // articulated-body inertia
  Vec6 pA;        // articulated-body bias force
  Mat6N U;        // IA S
  MatNN D_inv;    // (S^T U)^-1
  VecN u_bias;    // tau - S^T pA (tau = 0: all joint loads come from force elements)
};

struct VehicleData {
  // kin: vehicle motion at the current time, inertial axes
  Mat3 R_IV;
  Vec3 p_IV, v_IV, a_IV;   // origin position, velocity, acceleration
  Vec3 w_IV, alpha_IV;     // angular velocity, angular acceleration
};

struct Data {
  explicit Data(const Model& model);
  bool fits(const Model& model) const;

  int nv = 0;
  std::vector<SegmentData> seg;   // one per segment
  VehicleData vehicle;
  // kane (0 x 0 until allocate_kane())
  bool kane_allocated = false;
  MatX mass_matrix;        // seed a_pq (Eq. 23), nv x nv
  VecX forcing;            // seed f_p (Eq. 24), nv
  VecX generalized_active; // seed F_p (Eq. 18), nv
  MatX factor;             // tree-sparse Cholesky factor L of a_pq = L^T L (lower triangle), nv x nv
  // Built in place by its only user, solve_accelerations_dense (Eigen's LLT copied before it is
  // computed reads an uninitialized enum: UB), so a Data of a Kane run holds none.
  std::optional<Eigen::LLT<MatX>> llt;    // dense Cholesky of a_pq (reference path, solve_accelerations_dense)
  VecX udot;               // generalized accelerations, nv
  VecX qdot;               // coordinate rates, nq
  // force elements (model/elements.hpp)
  VecX element_out;        // values of Model::element_channels (stage: force)
  VecX wdot;               // rates of the internal states State::w, nw (stage: force)
  std::vector<AbaSegment> aba;     // articulated-body scratch, one per segment
  // rnea scratch (inverse dynamics)
  std::vector<Vec3> joint_force;   // force on segment k from its parent, through O_k [N]
  std::vector<Vec3> joint_moment;  // moment on segment k from its parent, about O_k [N m]
  VecX tau;                         // generalized forces from inverse dynamics, nv
};

// Sizes Data's Kane buffers for `model` (see the top of this file); does nothing once they are
// sized. Called by the Kane path itself, so a Data serves both formulations; the first Kane
// evaluation allocates, later ones do not.
void allocate_kane(const Model& model, Data& d);

}  // namespace occusim::model
