// Loads of the seat's support springs on the occupant (model/seat.hpp; equations in forces/seat.cpp
// and docs/seat.md).
#pragma once
#include "occusim/forces/elements.hpp"
#include "occusim/model/data.hpp"
#include "occusim/model/model.hpp"
#include "occusim/model/state.hpp"

namespace occusim::forces {

// Adds the loads to d.seg[k].F / .M, writes the element's channels into d.element_out and the
// rates of its internal states into d.wdot. Requires kinematics(). Allocates nothing.
// (apply_seat(m, s, d) is declared by the element list in forces/elements.hpp.)

}  // namespace occusim::forces
