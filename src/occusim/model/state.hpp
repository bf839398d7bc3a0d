// State: everything that changes in time and is integrated (docs/architecture.md decision 1).
#pragma once
#include "occusim/math/types.hpp"
#include "occusim/model/model.hpp"

namespace occusim::model {

// Prescribed vehicle motion, integrated alongside the occupant from the pulse.
struct VehicleState {
  Vec3 p_IV = Vec3::Zero();       // vehicle origin in R, inertial axes [m]
  Quat q_IV = Quat::Identity();   // orientation R_IV
  Vec3 v_IV = Vec3::Zero();       // velocity of the vehicle origin, inertial axes [m/s]
  Vec3 w_V = Vec3::Zero();        // angular velocity of the vehicle, vehicle axes [rad/s]
};

struct State {
  double t = 0.0;     // time [s]
  VecX q;             // generalized coordinates (nq)
  VecX u;             // generalized speeds (nv)
  VecX w;             // force-element internal states (Model::nw; model/elements.hpp)
  VehicleState vehicle;
};

// The scenario's initial state: joint q0/u0 of every segment, vehicle at rest pose with v0, w0.
State initial_state(const Model& model);

// Number of scalars in the flat integration vector: 13 vehicle + nq + nv + nw.
int flat_size(const Model& model);
// Flat layout: [p_IV(3) q_IV(w,x,y,z) v_IV(3) w_V(3) q(nq) u(nv) w(nw)].
void pack(const State& s, VecX& y);
void unpack(const VecX& y, double t, State& s);

// Renormalizes every quaternion (vehicle, free and ball joints) in place (docs/architecture.md decision 7).
void normalize_quaternions(const Model& model, State& s);

}  // namespace occusim::model
