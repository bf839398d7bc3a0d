// Spring: a massless spring-damper between two points (a Kelvin element, as MADYMO calls it; ATB's
// "spring-dampers"): a tether, a hand held on a wheel, a foot strap, a harness. Parameters only;
// the loads are computed in forces/spring.cpp. YAML, equations and channels: docs/springs.md.
//
// Each end is a point fixed in the vehicle or on a segment. With p_a, p_b the ends in R and
//   L = |p_b - p_a|,  u = (p_b - p_a) / L,  L_dot = u . (v_b - v_a),
//   T = stiffness (L - length) + damping L_dot          (axial force, tension positive)  (S1)
// and T = max(0, T) for L > length, else 0, when tension_only (a strap or cable). End a is pulled
// by +T u, end b by -T u: equal, opposite and collinear, so momentum and angular momentum are kept.
// The elastic energy is V = stiffness (L - length)^2 / 2 (tension_only: only for L > length), whose
// negative gradient the elastic part of (S1) is.
#pragma once
#include <string>
#include <vector>

#include "occusim/math/types.hpp"

namespace occusim::model {

struct SpringEnd {
  int segment = -1;       // the segment carrying the point; -1 = fixed in the vehicle
  Vec3 p = Vec3::Zero();  // vehicle end: from the vehicle origin, vehicle axes; segment end: from
                          // the segment's mass centre G_k, segment axes [m]
  bool on_body() const { return segment >= 0; }
};

// Where a spring's channels are in Data::element_out (absolute indices, set by register_springs).
struct SpringChannels {
  int length = 0;         // L [m]
  int force = 0;          // T [N], tension positive
  int force_on_from = 0;  // first of 3: the force on end a, vehicle axes x, y, z [N]
};

struct Spring {
  std::string name;
  SpringEnd end[2];           // a (`from`) and b (`to`)
  double length = 0.0;        // free length [m], >= 0
  double stiffness = 0.0;     // [N/m], >= 0
  double damping = 0.0;       // [N s/m], >= 0
  bool tension_only = false;  // a strap: no force while L <= length, never a compression
  SpringChannels channels;  // (register_springs; end b gets the negative of force_on_from)
};

}  // namespace occusim::model
