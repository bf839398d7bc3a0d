#include "occusim/model/contact.hpp"

#include <algorithm>
#include <stdexcept>

#include "occusim/model/model.hpp"

namespace occusim::model {

std::optional<ContactEllipsoid> default_contact_ellipsoid(const Shape& shape) {
  ContactEllipsoid e;
  switch (shape.kind) {
    case Shape::Kind::None: return std::nullopt;
    case Shape::Kind::Ellipsoid: e.semi_axes = shape.semi_axes; break;
    case Shape::Kind::EllipticCylinder:
    case Shape::Kind::EllipticFrustum:
      // Through the wider end's ellipse and both end centres. The occupant's cylinders are GEBOD
      // contact ellipsoids (ax, ay, c) with length = 2c, and its thigh's top ellipse is the GEBOD
      // thigh contact semi-axis (docs/occupant.md), so this returns those ellipsoids.
      e.semi_axes = Vec3(std::max(shape.ax_top, shape.ax_bottom), std::max(shape.ay_top, shape.ay_bottom),
                         0.5 * shape.length);
      break;
  }
  if (!(e.semi_axes.minCoeff() > 0.0)) return std::nullopt;
  return e;
}

namespace {

// `element`: the plane's index, or planes.size() + the pair's index (ScalarChannel::element).
void add_channel(Model& m, std::string name, const char* unit, int element) {
  m.element_channels.push_back({std::move(name), unit, ElementKind::contacts, element});
}

// penetration, normal force, friction force of one contact, under `prefix`.
int add_contact_channels(Model& m, const std::string& prefix, int element) {
  const int offset = static_cast<int>(m.element_channels.size());
  add_channel(m, prefix + ".penetration", "m", element);
  add_channel(m, prefix + ".normal_force", "N", element);
  add_channel(m, prefix + ".friction_force", "N", element);
  return offset;
}

const std::string& segment_name(const Model& m, int k, const std::string& element) {
  if (k < 0 || k >= static_cast<int>(m.segments.size()))
    throw std::invalid_argument("contact " + element + ": segment index " + std::to_string(k) +
                                " out of range");
  return m.segments[k].name;
}

int add_state(Model& m, const ForceLaw& law) { return law.hysteresis() ? m.nw++ : -1; }

// The intrusion tables' kinks join the pulse breakpoints, so the integrators step to them
// (docs/architecture.md decision 7). Sorted and unique, so registering twice changes nothing.
void merge_breakpoints(Model& m) {
  for (const ContactPlane& p : m.contacts.planes)
    m.breakpoints.insert(m.breakpoints.end(), p.intrusion.x.begin(), p.intrusion.x.end());
  std::sort(m.breakpoints.begin(), m.breakpoints.end());
  m.breakpoints.erase(std::unique(m.breakpoints.begin(), m.breakpoints.end()), m.breakpoints.end());
}

}  // namespace

// Channels per plane: plane.<name>.force.veh.{x,y,z} (the plane's force on the occupant, vehicle
// axes), then per segment plane.<name>.<segment>.{penetration, normal_force, friction_force}.
// Per pair: contact.<name>.{penetration, normal_force, friction_force}.
void register_contacts(Model& m) {
  for (ContactPlane& p : m.contacts.planes) {
    const int element = static_cast<int>(&p - m.contacts.planes.data());
    p.channel_offset = static_cast<int>(m.element_channels.size());
    p.state_offset = m.nw;
    for (const char* axis : {"x", "y", "z"}) add_channel(m, "plane." + p.name + ".force.veh." + axis, "N", element);
    for (PlaneSegment& ps : p.segments) {
      const std::string& segment = segment_name(m, ps.segment, p.name);
      ps.channel_offset = add_contact_channels(m, "plane." + p.name + "." + segment, element);
      ps.state = add_state(m, ps.law);
    }
  }
  for (ContactPair& c : m.contacts.pairs) {
    segment_name(m, c.segment[0], c.name);
    segment_name(m, c.segment[1], c.name);
    c.state_offset = m.nw;
    const int element = static_cast<int>(m.contacts.planes.size() + (&c - m.contacts.pairs.data()));
    c.channel_offset = add_contact_channels(m, "contact." + c.name, element);
    c.state = add_state(m, c.law);
  }
  merge_breakpoints(m);
}

}  // namespace occusim::model
