// Internal to scenario/: the pieces of the loader, one file each (load.cpp, load_segments.cpp,
// load_pulse.cpp). Not part of the public API.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "occusim/model/model.hpp"
#include "occusim/scenario/yaml_reader.hpp"

namespace occusim::model {
// The built-in data files, name -> YAML text, compiled in by cmake/embed_files.cmake.
const std::map<std::string, std::string>& embedded_occupants();  // from data/occupants/
const std::map<std::string, std::string>& embedded_seats();      // from data/seats/
}  // namespace occusim::model

namespace occusim::scenario::detail {

// A segment as read from YAML, before the parent-dependent quantities (xi) and q0/u0 are formed.
struct SegmentSpec {
  model::Segment seg;        // name, joint name/type, parent index, axes, mass, inertia, shape, r
  Vec3 parent_point = Vec3::Zero();  // joint location from the parent's G (or the vehicle origin) [m]
  std::vector<double> angles_deg;    // initial joint angles [deg]: 3, 2 (universal), 1 (revolute); empty = 0
  std::vector<double> rates;         // initial speeds: w (free/ball) or coordinate rates; empty = 0
  Vec3 position = Vec3::Zero();      // free only: initial displacement of O_k, vehicle axes [m]
  Vec3 velocity = Vec3::Zero();      // free only: initial velocity of O_k rel. vehicle, vehicle axes [m/s]
  std::string defined_at;            // "file:line" of its name, for duplicate-name messages
};

// A built-in data file (data/<dir>/<name>.yaml, compiled in), parsed, with a reader that reports
// its mistakes against that file.
struct BuiltinFile {
  Reader reader;
  YAML::Node doc;
  Field root() const { return Field{doc, "", doc.Mark()}; }
};
// The built-in `kind` ("occupant", "seat") named by the string at f, from `all` (name -> YAML
// text); an unknown name is reported at f with the names available ("did you mean"). nullopt
// after any error (load_builtin.cpp).
std::optional<BuiltinFile> read_builtin_file(Reader& r, const Field& f, const std::map<std::string, std::string>& all,
                                             const std::string& kind, const std::string& dir);

// Reads a `segments:` list, appending to `specs` (which may already hold a built-in occupant's
// segments: those may be parents, and their names may not be reused).
void read_segments(Reader& r, const Field& list, std::vector<SegmentSpec>& specs);

// Reads initial joint angles for a joint type: [a, b, g] (free, ball, bryant), [t1, t2] (universal),
// a number (revolute). Used for `initial` and for `occupant.posture`.
std::optional<std::vector<double>> read_angles(Reader& r, const Field& f, model::JointType type);

// Forms model segments: xi = r_parent + parent_point (parent_point alone on the vehicle), q0, u0.
std::vector<model::Segment> to_model_segments(const std::vector<SegmentSpec>& specs);

// Reads `vehicle.pulse`; CSV paths are relative to base_dir.
void read_pulse(Reader& r, const Field& pulse, const std::string& base_dir, model::VehiclePulse& out);

// Force-element sections (issue 3), read after the bodies are built so that segment names
// resolve: read_<name> reads the sections of its type (model/element_types.hpp) from the root map
// and fills its part of the model (model/<element>.hpp). One file each, scenario/load_<element>.cpp.
#define OCCUSIM_DECLARE_READ(name, Storage, section, second, hint) \
  void read_##name(Reader& r, const Field& root, model::Model& m);
OCCUSIM_FORCE_ELEMENTS(OCCUSIM_DECLARE_READ)
#undef OCCUSIM_DECLARE_READ
// `bounds.edge_width` of a panel (plane or seat surface; forces/panel_edge.hpp) into `out` [m]:
// >= 0 and at most the smaller half-width (load_planes.cpp).
void read_edge_width(Reader& r, const Field& bounds, double half_u, double half_v, double& out);
// `plots:` (load_plots.cpp), read last: channel names are checked against the finished model's.
void read_plots(Reader& r, const Field& root, const model::Model& m, const sim::ChannelSpec& spec,
                std::vector<PlotSpec>& out);
// `injury:` (load_injury.cpp): segment and joint names for the injury criteria.
void read_injury(Reader& r, const Field& root, const model::Model& m, InjurySpec& out);

}  // namespace occusim::scenario::detail

namespace occusim::scenario::detail {

// A table [[x, y], ...] with x strictly increasing (and x[0] >= 0 when nonnegative_x).
bool read_table(Reader& r, const Field& f, model::Table& out, bool nonnegative_x = true);
// A force-deflection law (model/force_law.hpp) from a map with keys
//   stiffness: N/m (or N m/rad)      | table: [[deflection, force], ...] (x increasing from 0)
//   damping: N s/m, permanent_fraction: 0..1 (unloading hysteresis)
// Exactly one of stiffness / table is required. `unit_force`/`unit_deflection` name the units in
// messages (e.g. "N", "m" or "N m", "rad"). Returns false after reporting mistakes.
bool read_force_law(Reader& r, const Field& f, model::ForceLaw& out, const char* unit_force = "N",
                    const char* unit_deflection = "m");
// Friction from a map {mu: >= 0, v_slip: > 0 (m/s)}, or a plain number (mu).
bool read_friction(Reader& r, const Field& f, model::Friction& out);
// A name that becomes part of channel names ("belt.<name>.tension") and of file names: letters,
// digits, '_', '-' (so no comma, quote, newline, slash, control character or dot).
std::optional<std::string> read_channel_name(Reader& r, const Field& f);
// The message for a name that breaks scenario/names.hpp's rule.
std::string channel_name_error(const std::string& s);
// A point fixed in the vehicle, {vehicle: [x, y, z]} (vehicle axes, from the vehicle origin), or
// on a segment, {segment: NAME, point: [x, y, z]} (segment axes, from its mass centre G_k), in the
// map f (whose keys the caller checks): segment -1 or the segment's index, and p (load_belts.cpp).
void read_attachment_point(Reader& r, const Field& f, const model::Model& m, int& segment, Vec3& p);
// A segment name -> index, with a "did you mean" error when unknown.
std::optional<int> read_segment_ref(Reader& r, const Field& f, const model::Model& m);

}  // namespace occusim::scenario::detail
