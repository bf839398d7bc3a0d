// The force elements of a model (issue 3): each element type keeps its parameters in its own
// header (joint_restraint.hpp, seat.hpp, belt.hpp, contact.hpp), its loads in forces/, its YAML in
// scenario/load_<element>.cpp; the types are listed once, in model/element_types.hpp. Here:
//   - every element reports scalar output channels (name, unit); it writes their values into
//     Data::element_out[offset + i], with `offset` assigned by finalize_elements();
//   - an element may own internal states w (e.g. a contact's maximum deflection for hysteresis,
//     a load limiter's webbing payout), integrated with the motion: State::w[offset + i], whose
//     rates it writes into Data::wdot.
#pragma once
#include <string>
#include <vector>

#include "occusim/model/element_types.hpp"

namespace occusim::model {

struct ScalarChannel {
  std::string name;  // e.g. "belt.shoulder.tension"
  std::string unit;  // e.g. "N"
  // The element that writes it: its type (set by finalize_elements) and its index among that
  // type's elements (set by the type's register_<name>; -1 where the type has one element, the seat).
  ElementKind kind = ElementKind::joint_restraints;
  int element = -1;
};

struct Model;

// Assigns channel and state offsets of every element in m, type by type in the order of
// element_types.hpp, filling m.element_channels and m.nw. Called once after the elements are set.
void finalize_elements(Model& m);

// Per element type, implemented in model/<element>.cpp: append the channels and state count of
// every element of that type and store the offsets in its parameters.
#define OCCUSIM_DECLARE_REGISTER(name, Storage, section, second, hint) void register_##name(Model& m);
OCCUSIM_FORCE_ELEMENTS(OCCUSIM_DECLARE_REGISTER)
#undef OCCUSIM_DECLARE_REGISTER

}  // namespace occusim::model
