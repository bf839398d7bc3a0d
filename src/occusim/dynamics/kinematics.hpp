// Position and velocity kinematics of the segment tree on the moving vehicle
// (seed Eqs. 5, 9, 14; partial-velocity columns of each joint, Eqs. 10 and 12).
#pragma once
#include "occusim/model/data.hpp"
#include "occusim/model/model.hpp"
#include "occusim/model/state.hpp"

namespace occusim::dynamics {

// Vehicle pose, velocity and prescribed acceleration at s.t (docs/architecture.md decision 4). Stage: kin.
void vehicle_kinematics(const model::Model& m, const model::State& s, model::Data& d);

// Every segment's pose, velocity and joint subspace (H, T and their derivatives). Stage: kin.
// Requires vehicle_kinematics first.
void kinematics(const model::Model& m, const model::State& s, model::Data& d);

// Coordinate rates from speeds: q_dot = N(q) u (quaternions: q_dot = 1/2 q (0, w)).
void calc_qdot(const model::Model& m, const model::State& s, model::Data& d);

// Angular accelerations and mass-centre / joint accelerations from d.udot (seed Eqs. 13, 16).
// Requires kane() (for the partial velocities and remainders) and d.udot.
void calc_accelerations(const model::Model& m, model::Data& d);

// Kinetic energy of the occupant in R [J] (requires kinematics).
double kinetic_energy(const model::Model& m, const model::Data& d);
// Gravitational potential energy in R, zero at the inertial origin [J].
double potential_energy(const model::Model& m, const model::Data& d);

}  // namespace occusim::dynamics
