// Loads of the belts (see model/belt.hpp for the model and docs/belts.md for the equations).
#pragma once

#include "occusim/math/types.hpp"
#include "occusim/model/belt.hpp"
#include "occusim/forces/attachment.hpp"
#include "occusim/forces/elements.hpp"
#include "occusim/model/data.hpp"
#include "occusim/model/model.hpp"
#include "occusim/model/state.hpp"

namespace occusim::forces {

// Adds the loads to d.seg[k].F / .M, writes the element's channels into d.element_out and the
// rates of its internal states into d.wdot. Requires kinematics(). Allocates nothing.
// (apply_belts(m, s, d) is declared by the element list in forces/elements.hpp.)

// Position and velocity of a belt point in R, inertial axes (forces/attachment.hpp; requires kinematics).
using BeltPointMotion = PointMotion;
BeltPointMotion belt_point_motion(const model::BeltPoint& pt, const model::Data& d);

// Length of the webbing through all its points at the pose in d [m] (requires kinematics).
double belt_length(const model::Belt& b, const model::Data& d);
// Length of the straight stretch from point i to point i + 1 [m].
double belt_segment_length(const model::Belt& b, const model::Data& d, int i);

// Elastic tension T_el(e) [N]: 0 for e <= 0, stiffness * e, or the table (held at 0 below its
// first strain, extended with its last slope beyond its last strain).
double belt_elastic_tension(const model::Belt& b, double strain);
// The smallest strain with T_el(e) = tension > 0 (inverse of belt_elastic_tension).
double belt_strain_at(const model::Belt& b, double tension);

// The tension law at current length L [m], its rate L_dot [m/s], time t [s] and payout [m]
// (model/belt.hpp): tension >= 0 [N], strain e [1], the payout rate [m/s] (0 without a load
// limiter) and the unstretched length in use L_r [m].
struct BeltTension {
  double tension = 0.0, strain = 0.0, payout_rate = 0.0, unstretched_length = 0.0;
};
BeltTension belt_tension(const model::Belt& b, double L, double L_dot, double t, double payout);

// L0 from the geometric length at t = 0: + slack, or shortened to carry the pretension.
double belt_reference_length(const model::Belt& b, double initial_length);
// fit_belts (declared in forces/elements.hpp, called by setup::fit_elements) sets initial_length and
// reference_length of every belt from the pose in d; it reports a stretch shorter than 1 micrometre
// (its direction is undefined) at "belts[i].points[j]" and a pretensioner that would retract all of
// its webbing at "belts[i].pretensioner.length".

}  // namespace occusim::forces
