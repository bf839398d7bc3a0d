// model.json: what the report needs to draw a run (docs/report.md, "model.json").
//   - segments: name, parent, shape (type, dimensions, where it sits: centred at the mass centre
//     G_k, axes along the segment axes; for cylinders and frustums the top = proximal ellipse at
//     z = -length/2, z head-to-toe), and the joint centre O_k from G_k (= -r_k, segment axes);
//   - belts: routing points in webbing order, each a vehicle anchor (vehicle axes, from the
//     vehicle origin) or a body point (segment name, from G_k in segment axes);
//   - seat surfaces and intrusion planes: point, normal and, when bounded, centre, in-plane axes
//     and half-widths (vehicle axes); planes also their intrusion table; contact pairs, joint
//     restraints: names and segments (each element type writes its own keys: output/element_json.hpp);
//   - the vehicle frame (SAE J211: x forward, y right, z down) and the scenario's main parameters.
// Everything in SI units. The pose of segment k at each output time comes from the channels
// SEGMENT.cg.pos.veh.{x,y,z} and SEGMENT.angle.veh.{alpha,beta,gamma} (R_VK = Rx(a) Ry(b) Rz(g)).
#pragma once
#include <nlohmann/json.hpp>

#include "occusim/model/model.hpp"
#include "occusim/scenario/scenario.hpp"

namespace occusim::output {

// Geometry of the model for drawing (segments, belts, seat, planes, frame).
nlohmann::json geometry_json(const model::Model& m);

// The scenario's main parameters for the report's table (title, duration, rate, integrator,
// settling, vehicle velocity and pulse, occupant mass, element counts).
nlohmann::json parameters_json(const scenario::Scenario& sc);

// {"format": "occusim-model", "version": 1, "geometry": ..., "parameters": ...}.
nlohmann::json model_json(const scenario::Scenario& sc);

}  // namespace occusim::output
