// Belt: tension-only webbing from a vehicle anchor through points on the body and vehicle (issue 3.2).
// Parameters only; the loads are computed in forces/belt.cpp. Equations and sources: docs/belts.md.
//
// A belt is ONE continuous webbing through an ordered list of points (first and last: the ends,
// usually anchors in the vehicle; in between: D-ring, points on the body, latch plate ...). The
// webbing slips without friction through the intermediate points, so it carries a single tension T.
//   L   = sum of |p_{i+1} - p_i|                      current length [m]
//   L_r = L0 - retraction(t) + payout                  unstretched length of the webbing in use [m]
//   e   = (L - L_r) / L_r                              engineering strain [1]
//   T   = max(0, T_el(e) + damping * de/dt) for e > 0, else 0     (tension only)
// At each body point the webbing pulls with T (u_prev + u_next) (unit vectors towards the
// neighbouring points), the negative gradient of the elastic energy L_r * integral_0^e T_el.
#pragma once
#include <string>
#include <vector>

#include "occusim/math/types.hpp"
#include "occusim/model/table.hpp"

namespace occusim::model {

struct BeltPoint {
  int segment = -1;       // the body segment carrying the point; -1 = fixed in the vehicle
  Vec3 p = Vec3::Zero();  // vehicle point: from the vehicle origin, vehicle axes; body point: from
                          // the segment's mass centre G_k, segment axes [m]
  std::string name;       // label in channel names (body points default to the segment name)
  bool on_body() const { return segment >= 0; }
};

// A named stretch of the webbing between two of its points, reported as its own channels.
struct BeltPart {
  std::string name;
  int from = 0, to = 1;  // point indices, from < to
};

// Load limiter (force-limiting retractor): above the cap the retractor pays webbing out. A
// viscoplastic regularization of the rigid-plastic limiter (docs/belts.md):
//   d(payout)/dt = max(0, T_trial - force) / (payout_damping + damping * (1 + e) / L_r)
// so that T = force + payout_damping * d(payout)/dt: the tension exceeds the cap by the payout
// rate times payout_damping (10 N s/m: 30 N at 3 m/s), and the rate law stays integrable.
struct LoadLimiter {
  double force = 0.0;            // tension cap [N]; 0 = no limiter
  double payout_damping = 10.0;  // c_payout [N s/m]
  bool active() const { return force > 0.0; }
};

// Pretensioner: a prescribed retraction of `length` of webbing into the retractor, starting at
// `start`, over `duration`, as a smooth step (C1: no jump in the retraction rate):
//   retraction(t) = length * s^2 (3 - 2 s),  s = clamp((t - start) / duration, 0, 1).
struct Pretensioner {
  double start = 0.0;     // [s]
  double duration = 0.0;  // [s] (> 0 when active)
  double length = 0.0;    // [m]; 0 = no pretensioner
  bool active() const { return length > 0.0; }
  double retraction(double t) const;       // [m]
  double retraction_rate(double t) const;  // [m/s]
};

// Where a belt's channels are in Data::element_out (absolute indices, set by register_belts): the
// one layout that model/belt.cpp names and forces/belt.cpp writes.
struct BeltChannels {
  int tension = 0, length = 0, strain = 0;  // [N], [m], [1]
  int payout = -1;      // [m], with a load limiter, else -1
  int retraction = -1;  // [m], with a pretensioner, else -1
  int parts = 0;        // first of 2 per part: tension [N], length [m]
  int points = 0;       // first of 3 per body point: force on it, vehicle axes x, y, z [N]
};

struct Belt {
  std::string name;
  std::vector<BeltPoint> points;  // at least 2, in webbing order
  std::vector<BeltPart> parts;    // optional
  // Elastic tension T_el(e) for strain e > 0: `table` when not empty (strain -> N, starting at
  // force 0, nondecreasing; beyond its last point extended with its last slope), else stiffness * e.
  double stiffness = 0.0;  // [N per unit strain] (= EA of the webbing)
  Table table;
  double damping = 0.0;    // [N s]: tension damping * de/dt (per unit strain rate), only while taut
  // Reference length at t = 0 (setup::fit_elements): L0 = initial_length + slack, or
  // L0 such that T_el((initial_length - L0) / L0) = pretension. At most one of the two is nonzero.
  double slack = 0.0;       // [m]
  double pretension = 0.0;  // [N]
  LoadLimiter limiter;
  Pretensioner pretensioner;
  // false: unbuckled, the webbing carries no tension (sim::settle's first phase, before the belt
  // is fitted to the settled occupant; docs/belts.md "Fitting after settling").
  bool fastened = true;
  double initial_length = 0.0;    // geometric length at the initial state [m] (setup::fit_elements)
  double reference_length = 0.0;  // L0: unstretched length at t = 0 [m] (setup::fit_elements)

  // Channels (register_belts, in this order): tension, length, strain, [payout], [retraction], then
  // per part tension and length, then per body point the force on it in vehicle axes x, y, z.
  BeltChannels channels;
  int state_offset = 0;  // its payout state in State::w, when load-limited (finalize_elements)
};

// The label of point i in channel names: its name, else the segment name (with "_<i>" appended
// when another body point of the belt is on the same segment without a name).
std::string belt_point_label(const Belt& b, int i, const std::vector<std::string>& segment_names);

}  // namespace occusim::model
