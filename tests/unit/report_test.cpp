// report.html and model.json (issue 6): escaping of data inlined in <script>, the geometry written
// for drawing against the scenario's own numbers, frame decimation, peaks at the full rate, the
// CSV reader, and `occusim report` on the command line. The page itself is tested in a real
// browser by web/test/report_browser.test.mjs (CTest: report.browser).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "../support/cli.hpp"
#include "../support/temp_dir.hpp"
#include "occusim/output/csv_reader.hpp"
#include "occusim/output/csv_writer.hpp"
#include "occusim/output/model_json.hpp"
#include "occusim/output/report.hpp"
#include "occusim/scenario/scenario.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace occusim {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(Report, EscapedJsonHasNoMarkupCharactersAndParsesToTheSameValue) {
  const std::string nasty = "</script><script>alert(1)</script><!-- & \xE2\x80\xA8 \xE2\x80\xA9 end";
  const json j = {{"title", nasty}, {"list", {nasty, 1.5}}};
  const std::string e = output::escape_json_for_script(j.dump());
  for (const char* bad : {"<", ">", "&", "\xE2\x80\xA8", "\xE2\x80\xA9"}) EXPECT_EQ(e.find(bad), std::string::npos) << bad;
  EXPECT_NE(e.find("\\u003c/script\\u003e"), std::string::npos);
  EXPECT_NE(e.find("\\u2028"), std::string::npos);
  EXPECT_NE(e.find("\\u2029"), std::string::npos);
  EXPECT_EQ(json::parse(e), j);  // a JSON parser (as the page's JSON.parse) reads back the original text
}

TEST(Report, ScenarioTextCannotCloseTheDataScript) {
  json data = {{"title", "</script><script>alert(1)</script>"}, {"frames", json::object()}};
  const std::string html = output::report_html(data);
  // Only the page's own two script elements end: the data and the bundle.
  EXPECT_EQ(count(html, "</script"), 2u);
  EXPECT_EQ(count(html, "<script"), 2u);
  EXPECT_EQ(html.find("alert(1)</"), std::string::npos);
  EXPECT_GT(output::report_bundle_js().size(), 100000u);  // three.js and uPlot are inside
  EXPECT_EQ(output::report_bundle_js().find("</script"), std::string::npos);
}

const scenario::Scenario& belted() {
  static const scenario::Scenario sc =
      scenario::load_file(std::string(OCCUSIM_SOURCE_DIR) + "/tests/data/scenarios/belted_50th.yaml");
  return sc;
}

const json& find_named(const json& list, const std::string& name) {
  for (const auto& e : list)
    if (e["name"] == name) return e;
  throw std::runtime_error("no " + name);
}

TEST(ModelJson, ShapesAndBeltPointsAreTheScenarioFiles) {
  const json g = output::model_json(belted())["geometry"];
  // Numbers as written in data/occupants/ucin-50th-male.yaml and tests/data/scenarios/belted_50th.yaml.
  const json& head = find_named(g["segments"], "head")["shape"];
  EXPECT_EQ(head["type"], "ellipsoid");
  EXPECT_EQ(head["semi_axes"], json({0.0993, 0.0780, 0.1443}));
  const json& thigh = find_named(g["segments"], "thigh_left")["shape"];
  EXPECT_EQ(thigh["type"], "elliptic_frustum");
  EXPECT_EQ(thigh["top"], json({0.085, 0.085}));
  EXPECT_EQ(thigh["bottom"], json({0.06, 0.06}));
  EXPECT_DOUBLE_EQ(thigh["top_z_K"].get<double>(), -0.216);  // proximal end: -length/2 (z head to toe)
  const json& pelvis = find_named(g["segments"], "pelvis")["shape"];
  EXPECT_EQ(pelvis["type"], "elliptic_cylinder");
  EXPECT_DOUBLE_EQ(pelvis["length"].get<double>(), 0.2195);
  const json& belt = find_named(g["belts"], "three_point");
  ASSERT_EQ(belt["points"].size(), 10u);
  EXPECT_EQ(belt["points"][0], json({{"name", "retractor"}, {"segment", "vehicle"}, {"p_V", {-0.30, -0.32, 0.25}}}));
  EXPECT_EQ(belt["points"][2],
            json({{"name", "shoulder"}, {"segment", "upper_torso"}, {"p_K", {0.0874, -0.115, -0.165}}}));
  EXPECT_EQ(belt["tension_channel"], "belt.three_point.tension");
}

TEST(ModelJson, EveryBeltPointAndJointOffsetEqualsTheModel) {
  const model::Model& m = belted().model;
  const json g = output::geometry_json(m);
  ASSERT_EQ(g["segments"].size(), m.segments.size());
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    const auto& seg = m.segments[k];
    const json& s = g["segments"][k];
    EXPECT_EQ(s["name"], seg.name);
    EXPECT_EQ(s["joint"], seg.joint_name);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(s["joint_from_cg_K"][i].get<double>(), -seg.r[i]) << seg.name;
  }
  for (std::size_t b = 0; b < m.belts.size(); ++b)
    for (std::size_t i = 0; i < m.belts[b].points.size(); ++i) {
      const auto& p = m.belts[b].points[i];
      const json& q = g["belts"][b]["points"][i];
      EXPECT_EQ(q["segment"], p.on_body() ? m.segments[p.segment].name : "vehicle");
      for (int k = 0; k < 3; ++k) EXPECT_EQ(q[p.on_body() ? "p_K" : "p_V"][k].get<double>(), p.p[k]);
    }
  const json par = output::parameters_json(belted());
  EXPECT_EQ(par["title"], "Belted 50th male, frontal 20 g sled");
  EXPECT_DOUBLE_EQ(par["duration_s"].get<double>(), 0.1);
  // The pulse table in SI: -20 g at 40 ms.
  EXPECT_NEAR(par["pulse"]["ax [m/s^2]"][1][1].get<double>(), -20 * 9.80665, 1e-9);
  EXPECT_NEAR(par["pulse"]["ax [m/s^2]"][1][0].get<double>(), 0.040, 1e-12);
}

output::ChannelTable synthetic(long rows) {
  output::ChannelTable t;
  t.channels = {{"time", "s"}, {"belt.b.tension", "N"}, {"seat.pan_site.normal_force", "N"}, {"head.cg.acc.veh.x", "m/s^2"}};
  t.columns.resize(4);
  for (long r = 0; r < rows; ++r) {
    t.columns[0].push_back(r * 1e-4);
    t.columns[1].push_back(r == 2345 ? 7000.5 : 10.0);     // one full-rate spike
    t.columns[2].push_back(r == 17 ? -300.0 : 100.0);      // a negative peak keeps its sign
    t.columns[3].push_back(0.0);
  }
  return t;
}

TEST(ReportData, DecimatesForDrawingOnlyAndKeepsTheLastRow) {
  output::ReportInputs in;
  in.channels = synthetic(5001);
  const json d = output::report_data(in);
  const json& f = d["frames"];
  EXPECT_EQ(f["rows"], 5001);
  EXPECT_EQ(f["stride"], 3);  // ceil(5001 / 2000)
  EXPECT_LE(f["count"].get<long>(), output::kMaxFrames + 1);
  const json& t = f["channels"]["time"]["values"];
  EXPECT_DOUBLE_EQ(t.back().get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(t[1].get<double>(), 3e-4);
  // The spike at row 2345 is not a drawn row, but the peak table has it.
  EXPECT_EQ(d["peaks_source"], "channels.csv");
  const json& peaks = d["peaks"];
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_EQ(peaks[0]["channel"], "belt.b.tension");
  EXPECT_DOUBLE_EQ(peaks[0]["peak"].get<double>(), 7000.5);
  EXPECT_DOUBLE_EQ(peaks[0]["time"].get<double>(), 0.2345);
  EXPECT_DOUBLE_EQ(peaks[1]["peak"].get<double>(), -300.0);
  EXPECT_TRUE(d["injury"].is_null());  // shown as "not computed"
}

TEST(ReportData, DefaultPlotsUseOnlyChannelsOfTheRun) {
  const json plots = output::default_plots(synthetic(3));
  ASSERT_EQ(plots.size(), 2u);  // head acceleration (x only) and belt tensions
  EXPECT_EQ(plots[0]["name"], "head_acceleration");
  ASSERT_EQ(plots[0]["y"].size(), 1u);
  EXPECT_EQ(plots[0]["y"][0]["unit"], "g");
  EXPECT_DOUBLE_EQ(plots[0]["y"][0]["scale"].get<double>(), 1.0 / 9.80665);
  EXPECT_EQ(plots[1]["y"][0]["channel"], "belt.b.tension");
  EXPECT_EQ(plots[0]["x"]["unit"], "ms");
}

TEST(CsvReader, ReadsWhatTheWriterWroteAndTheIncompleteMark) {
  const fs::path dir = test::fresh_temp_dir();
  fs::create_directories(dir);
  const std::string path = (dir / "c.csv").string();
  {
    output::CsvWriter w(path, {{"time", "s"}, {"a.b", "m/s^2"}});
    w.write_row({0.0, 1.25});
    w.write_row({0.001, -3e-7});
    w.finish("step size underflow at t = 0.001");
  }
  const output::ChannelTable t = output::read_channels_csv(path);
  ASSERT_EQ(t.channels.size(), 2u);
  EXPECT_EQ(t.channels[1].name, "a.b");
  EXPECT_EQ(t.channels[1].unit, "m/s^2");
  EXPECT_EQ(t.rows(), 2);
  EXPECT_EQ(t.columns[1][1], -3e-7);
  EXPECT_EQ(t.incomplete, "step size underflow at t = 0.001");
  std::ofstream(dir / "bad.csv") << "time [s],x [m]\n0,1\n0.1\n";
  EXPECT_THROW(output::read_channels_csv((dir / "bad.csv").string()), std::runtime_error);
}

using test::run_cli;

TEST(ReportCli, RunWritesModelAndReportAndReportRegeneratesIt) {
  const fs::path dir = test::fresh_temp_dir();
  fs::remove_all(dir);
  const std::string scen = std::string(OCCUSIM_SOURCE_DIR) + "/tests/data/scenarios/two_segments.yaml";
  ASSERT_EQ(run_cli("run -q " + scen + " -o " + dir.string()).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "model.json"));
  ASSERT_TRUE(fs::exists(dir / "report.html"));
  fs::remove(dir / "report.html");
  test::Cmd c = run_cli("report " + dir.string());
  EXPECT_EQ(c.exit_code, 0) << c.output;
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  fs::remove(dir / "channels.csv");
  c = run_cli("report " + dir.string());
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_NE(c.output.find("channels.csv: No such file or directory"), std::string::npos) << c.output;
}

}  // namespace
}  // namespace occusim
