// Model: the constants of a simulation (topology, inertia, shapes, vehicle pulse).
// Immutable once built by model::build(); all mutable state lives in State and Data.
//
// Frames and symbols follow the seed (Huston, Passerello & Kamman, "Dynamics of a crash victim"):
//   - R: inertial frame, SAE J211 axes (x forward, y right, z down; gravity along +z).
//   - vehicle: the moving root B1 with prescribed motion, same axes as R at t = 0.
//   - segment k: frame with origin at its reference point O_k (the joint with its parent), axes
//     x anterior, y right, z head-to-toe. At zero joint coordinates its axes are parallel to its parent's.
//   - xi_k (seed's xi): O_k from the parent's origin, in parent axes (the root: from the vehicle origin).
//   - r_k (seed's r): mass centre G_k from O_k, in segment axes.
#pragma once
#include <string>
#include <vector>

#include "occusim/math/types.hpp"
#include "occusim/model/elements.hpp"
#include "occusim/model/table.hpp"

namespace occusim::model {

// Joint types (docs/architecture.md decision 3). Coordinates q and speeds u per joint:
//   free      q: O_k position in vehicle axes (3), quaternion w,x,y,z of R_VK (4);
//             u: d/dt of that position in the vehicle frame, vehicle axes (3), w_VK in segment axes (3)
//   ball      q: quaternion of R_PK (4);         u: relative angular velocity in segment axes (3)
//   bryant    q: alpha, beta, gamma (seed Eq. 3); u: their rates (seed Eq. 10)
//   revolute  q: angle about axis1;              u: its rate
//   universal q: angle about axis1, then about axis2 (rotated by the first); u: their rates
//   fixed     none
enum class JointType { Free, Ball, Bryant, Revolute, Universal, Fixed };

const char* to_string(JointType t);
int joint_nq(JointType t);
int joint_nv(JointType t);

// Contact/visual shape of a segment, in segment axes, centred at the mass centre (seed Fig. 2).
struct Shape {
  enum class Kind { None, Ellipsoid, EllipticCylinder, EllipticFrustum };
  Kind kind = Kind::None;
  Vec3 semi_axes = Vec3::Zero();  // ellipsoid: (a, b, c) along x, y, z [m]
  double length = 0.0;            // cylinder / frustum: along segment z [m]
  double ax_top = 0.0, ay_top = 0.0;        // semi-axes of the proximal (top) ellipse [m]
  double ax_bottom = 0.0, ay_bottom = 0.0;  // semi-axes of the distal ellipse [m]
};

struct Segment {
  std::string name;
  std::string joint_name;      // e.g. "neck_pivot"; defaults to "<name>_joint"
  int parent = -1;             // parent segment index; -1 = the vehicle
  JointType joint = JointType::Fixed;
  Vec3 xi = Vec3::Zero();      // seed xi_k: O_k from the parent's origin, parent axes [m]
  Vec3 r = Vec3::Zero();       // seed r_k: G_k from O_k, segment axes [m]
  Vec3 axis1 = Vec3::UnitY();  // revolute / universal first axis, parent axes (unit)
  Vec3 axis2 = Vec3::UnitX();  // universal second axis, intermediate axes (unit)
  double mass = 0.0;                 // [kg]
  Mat3 inertia_G = Mat3::Zero();     // inertia about G_k, segment axes [kg m^2]
  Shape shape;
  // Layout in the generalized coordinates and speeds (filled by build()).
  int q_index = 0, nq = 0;
  int v_index = 0, nv = 0;
  std::vector<int> chain;    // segment indices from the root to this segment, inclusive (filled by build())
  std::vector<int> support;  // speed indices of every joint in `chain`, ascending (filled by build())
  // Initial joint state (coordinates nq, speeds nv).
  VecX q0, u0;
};

// Prescribed vehicle motion (docs/architecture.md decision 4): accelerations in vehicle axes, or the linear
// ones in inertial axes (a base driven by measured motion in a laboratory frame, e.g. NBDL's T1;
// docs/prescribed-motion.md). Displacement and velocity histories are turned into these
// acceleration tables by the loader (model/motion_history.hpp).
struct VehiclePulse {
  Table linear[3];   // acceleration of the vehicle origin [m/s^2], vehicle or inertial axes (below)
  Table angular[3];  // angular acceleration, vehicle axes [rad/s^2]
  bool linear_inertial = false;  // true: `linear` is in inertial axes, else in vehicle axes
  Vec3 v0 = Vec3::Zero();  // initial velocity of the vehicle origin, vehicle axes [m/s]
  Vec3 w0 = Vec3::Zero();  // initial angular velocity, vehicle axes [rad/s]
};

struct Model {
  std::string title;
  std::vector<Segment> segments;  // parents precede children
  int nq = 0, nv = 0;
  Vec3 gravity_I{0.0, 0.0, 9.80665};  // [m/s^2], inertial axes (z down)
  VehiclePulse vehicle;
  std::vector<double> breakpoints;    // sorted times where the pulse has kinks [s]
  // speed_parent[i]: the speed preceding speed i on its chain from the vehicle (the previous speed
  // of the same joint, else the last speed of the nearest ancestor joint with speeds); -1 at the
  // root. The sparsity pattern of a_pq (Featherstone 2008, Sec. 6.5 "lambda"). Filled by build().
  std::vector<int> speed_parent;
  std::vector<int> speed_segment;  // speed_segment[i]: the segment whose joint owns speed i

  // Force elements (issue 3): one member per type of model/element_types.hpp, `Storage name;`
  // (joint_restraints, seat, belts, contacts, ...). Set after build(), then finalize_elements().
#define OCCUSIM_ELEMENT_STORAGE(name, Storage, section, second, hint) Storage name;
  OCCUSIM_FORCE_ELEMENTS(OCCUSIM_ELEMENT_STORAGE)
#undef OCCUSIM_ELEMENT_STORAGE
  std::vector<ScalarChannel> element_channels;  // every element's output channels, in order
  int nw = 0;                                   // number of force-element internal states

  int find_segment(const std::string& name) const;  // -1 if absent
  double total_mass() const;
};

// Checks a spec (indices, masses, inertia) and fills the coordinate layout, the
// breakpoints and default initial joint states. Throws std::invalid_argument with a message.
Model build(Model spec);

}  // namespace occusim::model
