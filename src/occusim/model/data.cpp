#include "occusim/model/data.hpp"

namespace occusim::model {

Data::Data(const Model& model) : nv(model.nv) {
  seg.resize(model.segments.size());
  for (std::size_t k = 0; k < seg.size(); ++k) {
    const Segment& s = model.segments[k];
    seg[k].H = seg[k].Hdot = seg[k].T = seg[k].Tdot = Mat3X::Zero(3, s.nv);
  }
  aba.resize(seg.size());
  for (std::size_t k = 0; k < seg.size(); ++k) {
    const int n = model.segments[k].nv;
    aba[k].S.setZero(6, n);
    aba[k].U.setZero(6, n);
    aba[k].D_inv.setZero(n, n);
    aba[k].u_bias.setZero(n);
  }
  forcing = generalized_active = udot = tau = VecX::Zero(nv);
  qdot = VecX::Zero(model.nq);
  element_out = VecX::Zero(static_cast<int>(model.element_channels.size()));
  wdot = VecX::Zero(model.nw);
  joint_force.assign(seg.size(), Vec3::Zero());
  joint_moment.assign(seg.size(), Vec3::Zero());
}

void allocate_kane(const Model& model, Data& d) {
  if (d.kane_allocated) return;
  for (std::size_t k = 0; k < d.seg.size(); ++k) {
    SegmentData& sd = d.seg[k];
    const int n = static_cast<int>(model.segments[k].support.size());
    sd.w_partial = sd.v_partial = sd.w_partial_dot = sd.v_partial_dot = sd.IW = Mat3X::Zero(3, n);
    sd.u_support = VecX::Zero(n);
  }
  d.mass_matrix = d.factor = MatX::Zero(d.nv, d.nv);
  d.kane_allocated = true;
}

bool Data::fits(const Model& model) const {
  return nv == model.nv && seg.size() == model.segments.size() && qdot.size() == model.nq &&
         wdot.size() == model.nw && element_out.size() == static_cast<int>(model.element_channels.size());
}

}  // namespace occusim::model
