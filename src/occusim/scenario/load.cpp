// Scenario file -> Scenario: top-level keys, run options, vehicle, built-in occupant; then
// model::build(). Segments are read in load_segments.cpp, the pulse in load_pulse.cpp.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "occusim/io/files.hpp"
#include "occusim/scenario/load_parts.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/setup/fit_elements.hpp"
#include "occusim/sim/run.hpp"

namespace occusim::scenario {

namespace {
using detail::SegmentSpec;

void read_gravity(Reader& r, const Field& root, Vec3& g) {
  const auto f = r.optional(root, "gravity");
  if (!f) return;
  if (f->node.IsScalar() && (f->node.Scalar() == "off" || f->node.Scalar() == "none")) {
    g = Vec3::Zero();
  } else if (f->node.IsScalar()) {
    r.error(*f, "expected [gx, gy, gz] in m/s^2 (inertial axes, z down) or `off`, found " +
                    describe(f->node));
  } else {
    r.get(root, "gravity", g);
  }
}

void read_output(Reader& r, const Field& root, sim::Options& run) {
  const auto f = r.optional(root, "output");
  if (!f || !r.expect_map(*f)) return;
  r.check_keys(*f, {"rate", "lab_channels"});
  r.get(*f, "rate", run.output_rate, Limit::Positive);
}

// `output.lab_channels: [head, ...]`: segments that also get the laboratory-convention channels
// (sim::ChannelSpec, sim/channels.cpp). Read after the bodies so that names resolve.
void read_lab_channels(Reader& r, const Field& root, const model::Model& m, sim::ChannelSpec& spec) {
  const auto f = r.optional(root, "output");
  const auto list = f && f->node.IsMap() ? r.optional(*f, "lab_channels") : std::nullopt;
  if (!list || !r.expect_list(*list, 1)) return;
  for (const Field& item : r.items(*list))
    if (const auto k = detail::read_segment_ref(r, item, m)) spec.lab_segments.push_back(*k);
}

// RK4 samples the output on its own step grid, so the step must divide the output interval.
void check_rk4_step(Reader& r, const Field& root, const sim::Options& opt, double rate) {
  const double interval = 1.0 / rate;
  const double ratio = interval / opt.rk4_step;
  const double n = std::round(ratio);
  if (n >= 1.0 && std::abs(n * opt.rk4_step - interval) <= 1e-9 * interval) return;
  const auto integrator = r.optional(root, "integrator");
  const auto step = integrator ? r.optional(*integrator, "step") : std::nullopt;
  const Field at = step ? *step : integrator ? *integrator : root;
  r.error(at.mark, "integrator.step",
          "rk4 step " + fmt(opt.rk4_step) + " s does not divide the output interval 1/output.rate = " +
              fmt(interval) + " s (ratio " + fmt(ratio) + "); use e.g. " +
              fmt(interval / std::max(1.0, std::ceil(ratio))) + " s");
}

// Dopri5 treats a step below sim::Options::min_step as a numerical failure, so a max_step below it
// could never run (it failed at the start with a bare "Dopri5: need 0 < h_min <= h_max").
void check_max_step(Reader& r, const Field& at, double max_step) {
  const double floor = sim::Options{}.min_step;
  if (max_step < floor)
    r.error(at, fmt(max_step) + " s is below the smallest step the integrator takes, " + fmt(floor) +
                    " s (a smaller step is a numerical failure)");
}

// The run casts duration * rate to an integer (sim::output_count): range-checked here first, against
// the largest count a double holds exactly (2^53), a hard limit no --force lifts. The work limits
// (work_estimate.hpp: 1e8 output values, unless --force) refuse far smaller runs before they start.
void check_output_count(Reader& r, const Field& root, double duration, double rate) {
  constexpr double kMaxRepresentableCount = 9007199254740992.0;  // 2^53
  const double count = sim::output_sample_count(duration, rate);
  if (count <= kMaxRepresentableCount) return;
  r.error(*r.optional(root, "duration"), fmt(duration) + " s at output.rate " + fmt(rate) + " Hz gives " +
                                            fmt(count) + " output samples, more than a count can hold (2^53)");
}

void read_integrator(Reader& r, const Field& root, sim::Options& opt, double rate) {
  const auto f = r.optional(root, "integrator");
  if (f && r.expect_map(*f)) {
    r.check_keys(*f, {"method", "formulation", "rtol", "atol", "max_step", "step"});
    if (const auto fo = r.optional(*f, "formulation"))
      if (const auto name = r.choice(*fo, {"aba", "kane"}, "formulation"))
        opt.formulation = *name == "kane" ? dynamics::Formulation::Kane
                                          : dynamics::Formulation::ArticulatedBody;
    if (const auto m = r.optional(*f, "method"))
      if (const auto name = r.choice(*m, {"dopri5", "rk4"}, "integration method"))
        opt.method = *name == "rk4" ? sim::Options::Method::Rk4 : sim::Options::Method::Dopri5;
    r.get(*f, "rtol", opt.rtol, Limit::Positive);
    r.get(*f, "atol", opt.atol, Limit::Positive);
    if (r.get(*f, "max_step", opt.max_step, Limit::Positive)) check_max_step(r, *r.optional(*f, "max_step"), opt.max_step);
    r.get(*f, "step", opt.rk4_step, Limit::Positive);
  }
  if (opt.method == sim::Options::Method::Rk4) check_rk4_step(r, root, opt, rate);
}

void read_settle(Reader& r, const Field& root, sim::SettleOptions& s) {
  const auto f = r.optional(root, "settle");
  if (!f || !r.expect_map(*f)) return;
  r.check_keys(*f, {"duration", "damping", "fit_belts"});
  if (const auto d = r.required(*f, "duration"))
    if (const auto v = r.number(*d, Limit::Positive)) s.duration = *v;
  r.get(*f, "damping", s.damping, Limit::Positive);
  r.get(*f, "fit_belts", s.fit_belts);
}

void read_vehicle(Reader& r, const Field& root, const std::string& base_dir, model::VehiclePulse& v) {
  const auto f = r.optional(root, "vehicle");
  if (!f || !r.expect_map(*f)) return;
  r.check_keys(*f, {"initial_velocity", "initial_angular_velocity", "pulse"});
  r.get(*f, "initial_velocity", v.v0);
  r.get(*f, "initial_angular_velocity", v.w0);
  if (const auto p = r.optional(*f, "pulse")) detail::read_pulse(r, *p, base_dir, v);
}

// ---- built-in occupant -------------------------------------------------------------------------

// Parses the named built-in occupant into specs; its own mistakes are reported against its data file.
bool read_builtin(Reader& r, const Field& f, std::vector<SegmentSpec>& specs) {
  auto file = detail::read_builtin_file(r, f, model::embedded_occupants(), "occupant", "data/occupants");
  if (!file) return false;
  Reader& br = file->reader;
  const Field root = file->root();
  br.check_keys(root, {"name", "description", "segments", "joint_restraints"});
  if (const auto segs = br.required(root, "segments")) detail::read_segments(br, *segs, specs);
  return true;
}

// `posture`: initial angles by segment name, overriding those of the built-in occupant.
void apply_posture(Reader& r, const Field& posture, std::vector<SegmentSpec>& specs, std::size_t n) {
  if (!r.expect_map(posture)) return;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i) names.push_back(specs[i].seg.name);
  r.check_keys(posture, names, "segment");
  for (std::size_t i = 0; i < n; ++i)
    if (const auto f = r.optional(posture, specs[i].seg.name))
      if (const auto a = detail::read_angles(r, *f, specs[i].seg.joint)) specs[i].angles_deg = *a;
}

// False if the built-in occupant could not be read (its segments are missing from `specs`).
bool read_occupant(Reader& r, const Field& f, std::vector<SegmentSpec>& specs) {
  if (!r.expect_map(f)) return false;
  r.check_keys(f, {"builtin", "position", "posture", "joint_restraints"});
  const auto builtin = r.required(f, "builtin");
  if (!builtin || !read_builtin(r, *builtin, specs)) return false;
  const std::size_t n = specs.size();
  const auto root =
      std::find_if(specs.begin(), specs.end(), [](const SegmentSpec& s) { return s.seg.parent < 0; });
  if (root != specs.end()) r.get(f, "position", root->parent_point);  // the root's location in the vehicle
  if (const auto p = r.optional(f, "posture")) apply_posture(r, *p, specs, n);
  return true;
}

// ---- the whole file ----------------------------------------------------------------------------

// What the sections after the bodies (force elements, injury, plots) can be read against.
enum class Bodies {
  Built,       // the model, as the file gives it
  StandIn,     // every segment has its name, joint and place, with placeholders where the file's
               // values failed (their errors are reported): the sections' own mistakes can be checked
  Incomplete,  // some segments are missing (an unknown built-in occupant, a segment without a name):
               // references to segments, joints and channels cannot be checked
  None         // nothing to read the sections against
};

// The bodies with mass 1 kg and unit inertia (whether or not theirs failed: they are not used for
// physics, the file has errors), a free joint off the vehicle made a ball joint, and placeholder
// names that no reference can match for the unnamed. Empty if even these do not build.
std::optional<model::Model> stand_in(model::Model m, std::vector<SegmentSpec> specs) {
  for (std::size_t i = 0; i < specs.size(); ++i) {
    model::Segment& s = specs[i].seg;
    s.mass = 1.0;
    s.inertia_G = Mat3::Identity();
    if (s.joint == model::JointType::Free && s.parent >= 0) s.joint = model::JointType::Ball;
    if (s.name.empty()) s.name = "#" + std::to_string(i);
  }
  m.segments = detail::to_model_segments(specs);
  try {
    return model::build(std::move(m));
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

// Bodies: the built-in occupant's segments, then the custom ones; built into `model` (a stand-in
// after errors in them, so that the later sections are still read for their own errors).
Bodies read_bodies(Reader& r, const Field& root, model::Model& model) {
  std::vector<SegmentSpec> specs;
  const std::size_t errors = r.error_count();
  const auto occupant = r.optional(root, "occupant");
  const auto segments = r.optional(root, "segments");
  const bool builtin_ok = !occupant || read_occupant(r, *occupant, specs);
  if (segments) detail::read_segments(r, *segments, specs);
  if (!occupant && !segments) r.error(root, "no bodies: add `occupant` (a built-in occupant) or `segments`");
  if (!builtin_ok && specs.empty()) specs.emplace_back().seg.joint = model::JointType::Free;  // a model to read against
  if (specs.empty()) return Bodies::None;
  if (r.error_count() > errors) {
    const bool named = std::all_of(specs.begin(), specs.end(), [](const SegmentSpec& s) { return !s.seg.name.empty(); });
    auto m = stand_in(model, std::move(specs));
    if (!m) return Bodies::None;
    model = std::move(*m);
    return builtin_ok && named ? Bodies::StandIn : Bodies::Incomplete;
  }
  model.segments = detail::to_model_segments(specs);
  try {
    model = model::build(std::move(model));
  } catch (const std::invalid_argument& e) {
    const Field& at = segments ? *segments : *occupant;
    r.error(at.key_mark, at.path, std::string("invalid model: ") + e.what());
    return Bodies::None;
  }
  return Bodies::Built;
}

// The derived constants of the force elements on the initial state (setup/fit_elements.hpp);
// what cannot be fitted is reported at its key.
void fit_elements(Reader& r, const Scenario& sc, model::Model& m) {
  for (const forces::FitProblem& p : setup::fit_elements(m)) r.error(site(sc, p.key), p.message);
}

// The sections that refer to the bodies: force elements (model/element_types.hpp, in its order),
// lab channels, injury, plots. The elements are fitted to the initial pose when all is well.
void read_sections(Reader& r, const Field& root, Scenario& sc, bool fit) {
  const std::size_t errors = r.error_count();  // before: not about the elements (a typo in `titel:`)
#define OCCUSIM_READ(name, Storage, section, second, hint) detail::read_##name(r, root, sc.model);
  OCCUSIM_FORCE_ELEMENTS(OCCUSIM_READ)
#undef OCCUSIM_READ
  detail::read_injury(r, root, sc.model, sc.injury);
  model::finalize_elements(sc.model);
  if (fit && r.error_count() == errors) fit_elements(r, sc, sc.model);
  read_lab_channels(r, root, sc.model, sc.channels);
  detail::read_plots(r, root, sc.model, sc.channels, sc.plots);
}

// An error about a name the missing bodies might have had (follows from theirs, not a mistake).
bool is_unresolved_reference(const std::string& message) {
  for (const char* what : {"unknown segment \"", "unknown joint \"", "unknown channel \""})
    if (message.starts_with(what)) return true;
  return false;
}

// The sections against incomplete bodies: their own errors, without the unresolvable references.
void read_sections_without_references(Reader& r, const Field& root, Scenario& sc) {
  std::vector<Diagnostic> found;
  Reader quiet(r.file(), found);
  read_sections(quiet, root, sc, false);
  for (Diagnostic& d : found)
    if (!is_unresolved_reference(d.message)) r.error(d, d.message);
}

// The site of every key and list item of the file (Scenario::key_sites), so that the checks made
// after loading (the work limits, the belts fitted on the settled occupant) point into the file as
// it was loaded. The items of a list of scalars (a table row, a vector) are not recorded, nor
// nesting beyond kMaxSiteDepth or nodes beyond the first kMaxSites (their checks point at the
// file): an alias expands to its whole anchor each time it is used, so a walk of a "billion
// laughs" file would never end. One pass over each map (Reader::optional per key would be
// quadratic in a wide map).
constexpr int kMaxSiteDepth = 32;
constexpr std::size_t kMaxSites = 1000000;

bool is_list_of_scalars(const YAML::Node& n) {
  if (!n.IsSequence()) return false;
  for (const auto& item : n)
    if (!item.IsScalar()) return false;
  return true;
}

void record_key_sites(Reader& r, const Field& f, std::map<std::string, Diagnostic>& sites, std::size_t& visited,
                      int depth) {
  if (depth > kMaxSiteDepth || ++visited > kMaxSites) return;
  if (!f.path.empty()) sites.emplace(f.path, r.site(f));
  if (f.node.IsSequence() && !is_list_of_scalars(f.node)) {
    std::size_t i = 0;
    for (const auto& item : f.node) {
      if (visited > kMaxSites) return;
      const YAML::Mark mark = item.Mark().is_null() || item.IsNull() ? f.mark : item.Mark();  // as Reader::items
      record_key_sites(r, Field{item, index_path(f.path, i++), mark}, sites, visited, depth + 1);
    }
  } else if (f.node.IsMap()) {
    for (const auto& kv : f.node) {
      if (visited > kMaxSites) return;
      if (!kv.first.IsScalar()) continue;
      Field child{kv.second, child_path(f.path, kv.first.Scalar()), kv.second.Mark(), kv.first.Mark()};
      if (child.node.IsNull() || child.mark.is_null()) child.mark = child.key_mark;
      record_key_sites(r, child, sites, visited, depth + 1);
    }
  }
}

void record_key_sites(Reader& r, const Field& root, std::map<std::string, Diagnostic>& sites) {
  std::size_t visited = 0;
  record_key_sites(r, root, sites, visited, 0);
}

Scenario read_scenario(Reader& r, const Field& root, const std::string& base_dir) {
  Scenario sc;
  sc.file = r.file();
  if (!r.expect_map(root)) return sc;
  std::vector<std::string> keys = {"title",    "duration", "gravity",  "integrator", "output", "vehicle",
                                   "occupant", "segments", "settle",   "plots",      "injury"};
  for (const model::ElementTypeInfo& e : model::kElementTypes)  // the force elements' sections
    for (const std::string_view section : {e.section, e.second_section})
      if (!section.empty()) keys.emplace_back(section);
  r.check_keys(root, keys);
  r.get(root, "title", sc.model.title);
  if (const auto d = r.required(root, "duration"))
    if (const auto v = r.number(*d, Limit::Positive)) sc.run.duration = *v;
  read_gravity(r, root, sc.model.gravity_I);
  read_output(r, root, sc.run);
  if (sc.run.duration > 0.0) check_output_count(r, root, sc.run.duration, sc.run.output_rate);
  read_integrator(r, root, sc.run, sc.run.output_rate);
  read_settle(r, root, sc.settle);
  read_vehicle(r, root, base_dir, sc.model.vehicle);
  record_key_sites(r, root, sc.key_sites);
  // Every section is read whatever failed before it (a misspelt `titel:` used to hide every
  // error of the force elements, injury and plots); only the bodies are a prerequisite.
  switch (read_bodies(r, root, sc.model)) {
    case Bodies::Built: read_sections(r, root, sc, true); break;
    case Bodies::StandIn: read_sections(r, root, sc, false); break;
    case Bodies::Incomplete: read_sections_without_references(r, root, sc); break;
    case Bodies::None: break;
  }
  return sc;
}

// Diagnostics of the scenario file first, each file's in line order (they are found key by key);
// the first kMaxDiagnostics of them, then one saying how many more there are.
std::vector<Diagnostic> sorted(std::vector<Diagnostic> ds, const std::string& file) {
  std::stable_sort(ds.begin(), ds.end(), [&](const Diagnostic& a, const Diagnostic& b) {
    const bool fa = a.file != file, fb = b.file != file;
    return std::tie(fa, a.file, a.line, a.column) < std::tie(fb, b.file, b.line, b.column);
  });
  if (ds.size() <= kMaxDiagnostics) return ds;
  const std::size_t more = ds.size() - kMaxDiagnostics;
  ds.resize(kMaxDiagnostics);
  ds.push_back(Diagnostic{file, 0, 0, "", "and " + std::to_string(more) + " more errors (only the first " +
                                               std::to_string(kMaxDiagnostics) + " are shown)"});
  return ds;
}
}  // namespace

namespace {

// Where a second YAML document with content begins, if there is one. The parser is asked for two
// documents at most: yaml-cpp 0.7's YAML::LoadAll loops forever on some malformed input (found by
// fuzzing: tests/data/fuzz/yaml_loadall_hang.yaml), so it is not used.
struct ContentProbe : YAML::EventHandler {
  std::optional<YAML::Mark> first;  // of the document's first node with content
  void note(const YAML::Mark& m) {
    if (!first) first = m;
  }
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { note(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnMapEnd() override {}
};

std::optional<YAML::Mark> second_document(const std::string& yaml_text) {
  std::istringstream in(yaml_text);
  YAML::Parser parser(in);
  ContentProbe first, second;
  if (!parser.HandleNextDocument(first) || !parser.HandleNextDocument(second)) return std::nullopt;
  return second.first;
}

}  // namespace

Diagnostic site(const Scenario& sc, const std::string& path) {
  const auto it = sc.key_sites.find(path);
  Diagnostic d = it != sc.key_sites.end() ? it->second : Diagnostic{sc.file, 0, 0, path, ""};
  d.message.clear();
  return d;
}

Scenario load_string(const std::string& yaml_text, const std::string& file_name_for_messages,
                     const std::string& base_dir_for_csv) {
  std::vector<Diagnostic> diagnostics;
  Reader r(file_name_for_messages, diagnostics);
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
    // YAML::Load reads the first document only: what followed a `---` was silently ignored. (An
    // empty document after a trailing `---` is harmless.)
    if (const auto second = second_document(yaml_text))
      r.error(*second, "", "a second YAML document (after `---`) is not read; a scenario file holds one document");
  } catch (const YAML::Exception& e) {
    r.error(e.mark, "", "YAML syntax error: " + e.msg);
    throw ScenarioError(diagnostics);
  }
  if (doc.IsNull())
    r.error(YAML::Mark::null_mark(), "", "the file is empty; expected a map of scenario keys");
  Scenario sc = doc.IsNull() ? Scenario{} : read_scenario(r, Field{doc, "", doc.Mark()}, base_dir_for_csv);
  if (!diagnostics.empty()) throw ScenarioError(sorted(std::move(diagnostics), file_name_for_messages));
  return sc;
}

Scenario load_file(const std::string& path) {
  std::string text;
  try {  // a regular file of at most kMaxScenarioBytes: /dev/zero or a FIFO is refused at once
    text = io::read_regular_file(path, io::kMaxScenarioBytes);
  } catch (const io::FileError& e) {
    throw ScenarioError({Diagnostic{path, 0, 0, "", "cannot read the scenario file: " + e.reason}});
  }
  std::string base = std::filesystem::path(path).parent_path().string();
  return load_string(text, path, base.empty() ? "." : base);
}

}  // namespace occusim::scenario
