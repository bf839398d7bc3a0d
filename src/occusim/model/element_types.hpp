// The force-element types, listed once (issue 19; MuJoCo's one-list style, mjxmacro.h). Every layer
// iterates this list instead of naming the types itself:
//   model/     register_<name>(Model&)                   channels and internal states (finalize_elements)
//   forces/    apply_<name>(Model, State, Data)          the loads, in this order (forces/elements.cpp)
//              active_energy_<name>(Model)               energy the elements may inject (sim/energy_guard.cpp)
//   scenario/  read_<name>(Reader, root, Model)          its YAML sections, read in this order (load.cpp)
//   output/    describe_<name>(Model, json& geometry)    its part of model.json (output/model_json.cpp)
//   sim/       the failure hint below, for a run that fails at one of its channels (sim/diagnose.cpp)
// Each function lives in the element's own files (model/<e>.cpp, forces/<e>.cpp,
// scenario/load_<e>.cpp, output/<e>_json.cpp) and is declared by the list (elements.hpp of each layer).
// Adding an element type = those files + one line below (docs/architecture.md "Adding a force element").
//
// X(name, Storage, section, second_section, hint):
//   name            token that names the functions above, the ElementKind enumerator and the Model's
//                   member `Storage name;` that holds the elements' parameters (model/model.hpp)
//   section         the scenario's top-level YAML key it reads; second_section another one or ""
//   hint            what to change when the run fails at one of its channels (a step too large ...)
#pragma once
#include <array>
#include <string_view>

#include "occusim/model/belt.hpp"
#include "occusim/model/contact.hpp"
#include "occusim/model/joint_restraint.hpp"
#include "occusim/model/seat.hpp"
#include "occusim/model/spring.hpp"

#define OCCUSIM_FORCE_ELEMENTS(X)                                                                  \
  X(joint_restraints, std::vector<JointRestraint>, "joint_restraints", "",                         \
    "joint restraint stiffness or damping too high for the step")                                  \
  X(seat, Seat, "seat", "", "seat spring stiffness or damping too high for the step")              \
  X(belts, std::vector<Belt>, "belts", "", "belt stiffness or damping too high for the step")      \
  X(contacts, Contacts, "planes", "contacts",                                                      \
    "contact stiffness too high for the step (check the law's units: N/m)")                        \
  X(springs, std::vector<Spring>, "springs", "", "spring stiffness or damping too high for the step")

namespace occusim::model {

// One enumerator per element type, in the list's order.
enum class ElementKind {
#define OCCUSIM_ELEMENT_KIND(name, Storage, section, second, hint) name,
  OCCUSIM_FORCE_ELEMENTS(OCCUSIM_ELEMENT_KIND)
#undef OCCUSIM_ELEMENT_KIND
};

// What the list says of each type, indexed by ElementKind.
struct ElementTypeInfo {
  std::string_view name;            // e.g. "belts"
  std::string_view section;         // YAML key, e.g. "belts"
  std::string_view second_section;  // "" when it reads one section
  std::string_view hint;            // failure hint
};

inline constexpr std::array kElementTypes = {
#define OCCUSIM_ELEMENT_INFO(name, Storage, section, second, hint) ElementTypeInfo{#name, section, second, hint},
    OCCUSIM_FORCE_ELEMENTS(OCCUSIM_ELEMENT_INFO)
#undef OCCUSIM_ELEMENT_INFO
};

constexpr const ElementTypeInfo& element_type(ElementKind k) { return kElementTypes[static_cast<std::size_t>(k)]; }

}  // namespace occusim::model
