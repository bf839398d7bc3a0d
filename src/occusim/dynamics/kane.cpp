#include "occusim/dynamics/kane.hpp"

#include "occusim/dynamics/tree_cholesky.hpp"

namespace occusim::dynamics {

using model::Data;
using model::Model;
using model::Segment;
using model::SegmentData;

namespace {

// Partial velocities of segment k from the columns of one joint j of its chain.
// Rotational column h of joint j (seed Eq. 12): w_kp = h, v_kp = h x (p_Gk - p_Oj), since the
// joint rotates everything outboard of O_j; translational column t (free joint): v_kp = t.
// Derivatives along the motion: d/dt (h x d) = hdot x d + h x (v_Gk - v_Oj).
void joint_columns(const SegmentData& jd, SegmentData& kd, int col0) {
  const Vec3 d = kd.p_IG - jd.p_IO;
  const Vec3 d_dot = kd.v_IG - jd.v_IO;
  for (int c = 0; c < jd.H.cols(); ++c) {
    const int l = col0 + c;
    const Vec3 h = jd.H.col(c), hd = jd.Hdot.col(c);
    kd.w_partial.col(l) = h;
    kd.w_partial_dot.col(l) = hd;
    kd.v_partial.col(l) = h.cross(d) + jd.T.col(c);
    kd.v_partial_dot.col(l) = hd.cross(d) + h.cross(d_dot) + jd.Tdot.col(c);
  }
}

}  // namespace

void partial_velocities(const Model& m, const model::State& s, Data& d) {
  model::allocate_kane(m, d);  // the first Kane evaluation sizes its buffers (model/data.hpp)
  const model::VehicleData& v = d.vehicle;
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    const Segment& seg = m.segments[k];
    SegmentData& kd = d.seg[k];
    int col = 0;
    for (int j : seg.chain) {  // seed Eq. (9): the chain from the vehicle out to B_k
      joint_columns(d.seg[j], kd, col);
      col += m.segments[j].nv;
    }
    for (std::size_t i = 0; i < seg.support.size(); ++i) kd.u_support[i] = s.u[seg.support[i]];
    // udot = 0 parts of seed Eqs. (13) and (16), plus the vehicle's transport acceleration:
    // d/dt [v_V + w_V x (p_G - p_V)] = a_V + alpha_V x (p_G - p_V) + w_V x (v_G - v_V).
    kd.alpha_rem = v.alpha_IV + kd.w_partial_dot * kd.u_support;
    kd.a_rem = v.a_IV + v.alpha_IV.cross(kd.p_IG - v.p_IV) + v.w_IV.cross(kd.v_IG - v.v_IV) +
               kd.v_partial_dot * kd.u_support;
  }
}

void kane_equations(const Model& m, Data& d) {
  model::allocate_kane(m, d);
  d.mass_matrix.setZero();
  d.forcing.setZero();
  d.generalized_active.setZero();
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    const Segment& seg = m.segments[k];
    SegmentData& kd = d.seg[k];
    const Mat3 I_I = kd.R_IK * seg.inertia_G * kd.R_IK.transpose();  // I_kmn in R components
    kd.IW.noalias() = I_I * kd.w_partial;
    const int n = static_cast<int>(seg.support.size());
    for (int a = 0; a < n; ++a) {  // seed Eq. (23), lower triangle
      const int p = seg.support[a];
      for (int b = 0; b <= a; ++b)
        d.mass_matrix(p, seg.support[b]) += seg.mass * kd.v_partial.col(a).dot(kd.v_partial.col(b)) +
                                            kd.w_partial.col(a).dot(kd.IW.col(b));
    }
    const Vec3 inertia_force = -seg.mass * kd.a_rem;                                    // seed Eq. (20)
    const Vec3 inertia_torque = -I_I * kd.alpha_rem - kd.w_IK.cross(I_I * kd.w_IK);  // seed Eq. (21)
    for (int a = 0; a < n; ++a) {
      const int p = seg.support[a];
      const double Fp = kd.v_partial.col(a).dot(kd.F) + kd.w_partial.col(a).dot(kd.M);  // seed Eq. (18)
      d.generalized_active[p] += Fp;
      d.forcing[p] += Fp + kd.v_partial.col(a).dot(inertia_force) + kd.w_partial.col(a).dot(inertia_torque);
    }
  }
  for (int p = 0; p < d.nv; ++p)  // a_pq is symmetric
    for (int q = p + 1; q < d.nv; ++q) d.mass_matrix(p, q) = d.mass_matrix(q, p);
}

bool solve_accelerations(const Model& m, Data& d) {
  d.factor = d.mass_matrix;
  if (!tree_ltl_factor(m, d.factor)) return false;
  d.udot = d.forcing;
  tree_ltl_solve(m, d.factor, d.udot);
  return true;
}

bool solve_accelerations_dense(Data& d) {
  if (!d.llt) d.llt.emplace(d.nv);  // the reference path's check only: its first call allocates
  Eigen::LLT<MatX>& llt = *d.llt;
  llt.compute(d.mass_matrix);
  if (llt.info() != Eigen::Success) return false;
  d.udot = d.forcing;
  llt.solveInPlace(d.udot);
  return true;
}

}  // namespace occusim::dynamics
