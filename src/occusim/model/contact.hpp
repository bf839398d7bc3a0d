// Intrusion planes fixed in the vehicle and segment-to-segment contact pairs (issue 3.4, 3.5).
// Parameters only; the loads are computed in forces/contact_plane.cpp and forces/contact_pair.cpp,
// the geometry in forces/ellipsoid_geometry.hpp. Equations and YAML: docs/contact.md.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "occusim/math/types.hpp"
#include "occusim/model/force_law.hpp"
#include "occusim/model/table.hpp"

namespace occusim::model {

struct Shape;

// The contact surface of a segment: an ellipsoid with semi-axes along the segment axes, centred
// at G_k + centre_K (segment axes).
struct ContactEllipsoid {
  Vec3 semi_axes = Vec3::Zero();   // (a, b, c) along segment x, y, z [m], all > 0
  Vec3 centre_K = Vec3::Zero();    // ellipsoid centre from the mass centre G_k, segment axes [m]
  double bounding_radius() const { return semi_axes.maxCoeff(); }  // about the ellipsoid centre [m]
};

// The default contact ellipsoid of a shape (docs/contact.md, "Contact ellipsoids"):
//   ellipsoid          its semi-axes;
//   elliptic_cylinder, elliptic_frustum: (max(ax_top, ax_bottom), max(ay_top, ay_bottom), length / 2)
//     (for the occupant's cylinders, the GEBOD contact ellipsoids they were made from);
// centred at the mass centre. nullopt for a segment without a shape (Kind::None).
std::optional<ContactEllipsoid> default_contact_ellipsoid(const Shape& shape);

// One segment in contact with a plane: its ellipsoid, force law, friction and channels.
struct PlaneSegment {
  int segment = -1;
  ContactEllipsoid ellipsoid;
  ForceLaw law;                 // normal force vs penetration (hysteresis: one state d_max)
  Friction friction;
  int channel_offset = 0;       // penetration, normal_force, friction_force (register_contacts)
  int state = -1;               // index of d_max in State::w; -1 without hysteresis
};

// A plane fixed in the vehicle: the occupant is on the side the normal points to.
struct ContactPlane {
  std::string name;
  Vec3 point_V = Vec3::Zero();       // a point of the plane, vehicle axes [m]
  Vec3 normal_V = -Vec3::UnitZ();    // unit outward normal, toward the occupant, vehicle axes
  // Rectangular panel (bounded = true): contact where the contact point p lies within
  // |(p - centre) . axis_u| <= half_u and |(p - centre) . axis_v| <= half_v, faded out smoothly
  // across each edge over edge_width (forces/panel_edge.hpp); axis_v = normal x axis_u.
  bool bounded = false;
  Vec3 centre_V = Vec3::Zero();                           // rectangle centre, in the plane, vehicle axes [m]
  Vec3 axis_u_V = Vec3::Zero(), axis_v_V = Vec3::Zero();  // unit, in the plane, vehicle axes
  double half_u = 0.0, half_v = 0.0;                      // [m]
  double edge_width = 0.01;  // band over which contact fades out across each edge [m]; 0 = sharp (forces/panel_edge.hpp)
  // Prescribed intrusion: the plane translates by intrusion(t) * intrusion_dir_V (table empty: fixed).
  Table intrusion;                            // time [s] -> displacement [m], piecewise linear
  Vec3 intrusion_dir_V = Vec3::Zero();        // unit direction, vehicle axes (default: the normal)
  std::vector<PlaneSegment> segments;         // the segments that may touch this plane
  int channel_offset = 0;  // first of its channels in Data::element_out (register_contacts)
  int state_offset = 0;    // first of its internal states in State::w (register_contacts)
};

// A named pair of segments whose contact ellipsoids may touch (chin-chest, knee-knee, ...).
struct ContactPair {
  std::string name;
  int segment[2] = {-1, -1};
  ContactEllipsoid ellipsoid[2];
  ForceLaw law;
  Friction friction;
  int channel_offset = 0;  // penetration, normal_force, friction_force (register_contacts)
  int state_offset = 0;
  int state = -1;          // index of d_max in State::w; -1 without hysteresis
};

// The contact element type (model/element_types.hpp): intrusion planes and contact pairs, read
// together (they share the segments' contact ellipsoids) and registered planes first.
struct Contacts {
  std::vector<ContactPlane> planes;
  std::vector<ContactPair> pairs;
};

}  // namespace occusim::model
