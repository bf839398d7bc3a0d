// Tests of the `plots:` section (scenario/load_plots.cpp), plots.json (output/plots_json.cpp),
// reading a run back (output/run_reader.cpp) and the gnuplot input (output/gnuplot_script.cpp).
// The bad-file table (tests/data/bad/plots_*.yaml) checks the error messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "occusim/sim/channels.hpp"
#include "occusim/output/gnuplot_script.hpp"
#include "occusim/output/plots_json.hpp"
#include "occusim/output/run_reader.hpp"
#include "occusim/scenario/scenario.hpp"
#include "occusim/sim/run.hpp"

namespace occusim {
namespace {

namespace fs = std::filesystem;

const char* kBox = R"(
duration: 0.1
segments:
  - {name: box, parent: vehicle, joint: {type: free}, mass: 1, inertia: [0.01, 0.01, 0.01]}
)";

TEST(Plots, SectionIsReadWithUnitConversionsAndDefaults) {
  const auto sc = scenario::load_string(std::string(kBox) + R"(
plots:
  - name: motion
    title: "Box motion"
    y:
      - box.cg.pos.veh.x
      - {channel: box.cg.acc.inertial.x, label: "acc", unit: g}
      - {channel: box.cg.vel.veh.z, label: "up", scale: -1}
      - {channel: box.angvel.local.y, unit: deg/s}
  - name: versus
    x: {channel: box.cg.pos.veh.x, label: "x", unit: mm}
    y: [{channel: box.cg.pos.veh.z, unit: furlong, scale: 4.97e-3}]
)", "inline.yaml");
  ASSERT_EQ(sc.plots.size(), 2u);
  const auto& p = sc.plots[0];
  EXPECT_EQ(p.name, "motion");
  EXPECT_EQ(p.title, "Box motion");
  // x defaults to time in ms
  EXPECT_EQ(p.x.channel, "time");
  EXPECT_EQ(p.x.unit, "ms");
  EXPECT_DOUBLE_EQ(p.x.scale, 1000.0);
  ASSERT_EQ(p.y.size(), 4u);
  EXPECT_EQ(p.y[0].label, "box.cg.pos.veh.x");  // a bare channel: its own name, unit, scale 1
  EXPECT_EQ(p.y[0].unit, "m");
  EXPECT_DOUBLE_EQ(p.y[0].scale, 1.0);
  EXPECT_DOUBLE_EQ(p.y[1].scale, 1.0 / 9.80665);  // standard gravity
  EXPECT_EQ(p.y[2].unit, "m/s");                  // a sign change keeps the unit
  EXPECT_DOUBLE_EQ(p.y[2].scale, -1.0);
  EXPECT_NEAR(p.y[3].scale, 57.29577951308232, 1e-12);  // 180/pi
  const auto& q = sc.plots[1];
  EXPECT_EQ(q.title, "versus");  // title defaults to the name
  EXPECT_DOUBLE_EQ(q.x.scale, 1000.0);
  EXPECT_EQ(q.y[0].unit, "furlong");  // an explicit scale with any unit
  EXPECT_DOUBLE_EQ(q.y[0].scale, 4.97e-3);
}

TEST(Plots, DefaultListRefersOnlyToChannelsOfTheModel) {
  const auto sc = scenario::load_file(std::string(OCCUSIM_SOURCE_DIR) + "/scenarios/default.yaml");
  std::set<std::string> names;
  for (const auto& c : sim::channel_list(sc.model, sc.channels)) names.insert(c.name);
  std::set<std::string> plots;
  for (const auto& p : sc.plots) {
    plots.insert(p.name);
    EXPECT_TRUE(names.count(p.x.channel)) << p.x.channel;
    for (const auto& y : p.y) EXPECT_TRUE(names.count(y.channel)) << p.name << ": " << y.channel;
  }
  for (const char* n : {"vehicle_pulse", "head_acceleration", "upper_torso_acceleration", "belt_forces",
                        "seat_forces", "head_pitch", "head_excursion"})
    EXPECT_TRUE(plots.count(n)) << n;
  // A bare body has no head, belts or seat: only the vehicle pulse is left.
  const auto box = scenario::load_string(kBox, "inline.yaml");
  ASSERT_EQ(box.plots.size(), 1u);
  EXPECT_EQ(box.plots[0].name, "vehicle_pulse");
  // An empty list means no figures.
  EXPECT_TRUE(scenario::load_string(std::string(kBox) + "plots: []\n", "inline.yaml").plots.empty());
}

TEST(Plots, HeadAngleRelativeToTheChestIsTheProductOfTheTwoJoints) {
  // head.angle.upper_torso.* = Bryant angles of R_(upper torso, head) = R_(torso, neck) R_(neck, head):
  // for a planar posture (pitch only) the pitch adds up.
  const auto sc = scenario::load_string(R"(
duration: 0.01
occupant:
  builtin: ucin-50th-male
  posture: {neck: [0, 12, 0], head: [0, 7, 0]}
)", "inline.yaml");
  const auto channels = sim::channel_list(sc.model, sc.channels);
  int col = -1, neck = -1, head = -1;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    if (channels[i].name == "head.angle.upper_torso.beta") col = static_cast<int>(i);
    if (channels[i].name == "lower_neck.angle.beta") neck = static_cast<int>(i);
    if (channels[i].name == "head_neck.angle.beta") head = static_cast<int>(i);
  }
  ASSERT_GE(col, 0);
  std::vector<double> row;
  sim::Options o;
  o.duration = 0.001;
  o.output_rate = 1000.0;
  sim::run(sc.model, o, [&](const model::State& s, const model::Data& d) {
    if (!row.empty()) return;  // the initial posture only
    row.resize(channels.size());
    sim::sample(sc.model, sc.channels, s, d, row);
  });
  ASSERT_FALSE(row.empty());
  EXPECT_NEAR(row[col], row[neck] + row[head], 1e-9);
  EXPECT_NEAR(row[col], 19.0, 1e-9);
}

TEST(Plots, JsonHasExactlyTheAgreedSchema) {
  scenario::PlotSpec p{"shoulder_belt", "Shoulder-belt force", {"time", "time", "ms", 1000.0},
                       {{"belt.b.tension", "shoulder belt", "kN", 1e-3}}};
  const auto j = output::plots_json({p});
  const auto expected = nlohmann::json::parse(R"([{"name": "shoulder_belt", "title": "Shoulder-belt force",
    "x": {"channel": "time", "label": "time", "unit": "ms", "scale": 1000},
    "y": [{"channel": "belt.b.tension", "label": "shoulder belt", "unit": "kN", "scale": 0.001}]}])");
  EXPECT_EQ(j, expected) << j.dump();
}

fs::path write_run(const std::string& name, const std::string& title, const std::string& csv) {
  const fs::path dir = fs::temp_directory_path() / ("occusim_plots_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "channels.csv") << csv;
  std::ofstream(dir / "summary.json") << nlohmann::json{{"title", title}}.dump();
  scenario::PlotSpec p{"f", "Force & \"size\"", {"time", "time", "ms", 1000.0}, {{"a", "A", "kN", 1e-3}, {"b", "B", "kN", 1e-3}}};
  std::ofstream(dir / "plots.json") << output::plots_json({p}).dump();
  return dir;
}

TEST(Plots, RunDirectoryIsReadBackAndGnuplotGetsScaledColumnsAndLegends) {
  const fs::path d1 = write_run("1", "Run one", "time [s],a [N],b [N]\n0,1000,-500\n0.002,2500,0\n# INCOMPLETE: test\n");
  const fs::path d2 = write_run("2", "Run two", "time [s],b [N],a [N]\n0,7,8\n");
  const auto r1 = output::read_run_dir(d1.string()), r2 = output::read_run_dir(d2.string());
  EXPECT_EQ(r1.title, "Run one (INCOMPLETE)");  // its CSV says so
  EXPECT_TRUE(r1.csv.incomplete);
  ASSERT_EQ(r1.csv.rows.size(), 2u);
  EXPECT_EQ(r2.csv.column("a"), 2);
  ASSERT_EQ(r1.plots.size(), 1u);
  EXPECT_EQ(r1.plots[0].y[1].channel, "b");

  const auto one = output::gnuplot_figure(r1.plots[0], {&r1}, {"d1.dat"}, "/out/f.svg", output::FigureFormat::Svg);
  EXPECT_EQ(one.data[0], "0 1 -0.5\n2 2.5 0\n");  // time in ms, forces in kN
  EXPECT_EQ(one.legend, (std::vector<std::string>{"A", "B"}));
  EXPECT_NE(one.script.find("set output '/out/f.svg'"), std::string::npos) << one.script;
  EXPECT_NE(one.script.find("set title 'Force & \"size\"'"), std::string::npos) << one.script;
  EXPECT_NE(one.script.find("set xlabel 'time [ms]'"), std::string::npos);
  EXPECT_NE(one.script.find("set ylabel '[kN]'"), std::string::npos);

  const auto both = output::gnuplot_figure(r1.plots[0], {&r1, &r2}, {"d1.dat", "d2.dat"}, "f.svg",
                                           output::FigureFormat::Svg);
  EXPECT_EQ(both.data[1], "0 0.008 0.007\n");  // columns found by name, not position
  EXPECT_EQ(both.legend, (std::vector<std::string>{"Run one (INCOMPLETE): A", "Run one (INCOMPLETE): B",
                                                   "Run two: A", "Run two: B"}));
  fs::remove_all(d1);
  fs::remove_all(d2);
}

TEST(Plots, LongRunsAreThinnedToAtMost500PointsKeepingTheLast) {
  output::RunDir r;
  r.dir = "mem";
  r.csv.index = {{"time", 0}, {"a", 1}};
  for (int i = 0; i <= 1001; ++i) r.csv.rows.push_back({1e-4 * i, static_cast<double>(i)});
  r.plots = {{"f", "f", {"time", "time", "ms", 1000.0}, {{"a", "A", "1", 1.0}}}};
  const auto fig = output::gnuplot_figure(r.plots[0], {&r}, {"x.dat"}, "f.svg", output::FigureFormat::Svg);
  std::istringstream in(fig.data[0]);
  std::vector<double> a;
  for (double t, v; in >> t >> v;) a.push_back(v);
  // 1002 rows -> every 3rd (ceil(1002 / 500) = 3): 0, 3, ..., 999, then the last row, 1001.
  ASSERT_EQ(a.size(), 335u);
  EXPECT_EQ(a[1], 3.0);
  EXPECT_EQ(a[333], 999.0);
  EXPECT_EQ(a.back(), 1001.0);
}

TEST(Plots, MissingChannelInARunIsAnErrorNamingTheRun) {
  const fs::path d = write_run("3", "Run three", "time [s],a [N]\n0,1\n");
  const auto r = output::read_run_dir(d.string());
  try {
    output::gnuplot_figure(r.plots[0], {&r}, {"x.dat"}, "f.svg", output::FigureFormat::Svg);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no channel \"b\""), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace occusim
