// The one time-history CSV reader (output/csv_reader.hpp) and its adapters: every malformed file
// is an error naming PATH:LINE, what is wrong and what was expected; quoted and padded header cells,
// comment lines and the "# INCOMPLETE:" reason are read the same way for reports, plots, injury
// criteria and comparisons.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "../support/temp_dir.hpp"
#include "occusim/compare/curve.hpp"
#include "occusim/output/csv_reader.hpp"
#include "occusim/output/run_reader.hpp"
#include "occusim/output/time_history_csv.hpp"

namespace fs = std::filesystem;

namespace occusim {
namespace {

std::string write_csv(const std::string& name, const std::string& text) {
  const fs::path dir = test::fresh_temp_dir(fs::path(name).stem().string());  // one folder per file
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

// The message of the std::runtime_error that f throws ("" if none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(CsvReader, NonFiniteValueIsAnErrorNamingLineAndColumn) {
  for (const std::string bad : {"nan", "inf", "-inf", "1e999", "abc", "1.5x", ""}) {
    const std::string p = write_csv("nonfinite.csv", "time [s],x [m]\n0,1\n0.1," + bad + "\n");
    const std::string e = error_of([&] { output::read_channels_csv(p); });
    EXPECT_TRUE(contains(e, p + ":3: column 2 (\"x\"): not a finite number")) << bad << ": " << e;
  }
}

TEST(CsvReader, RowWidthMustBeTheHeaders) {
  const std::string shortp = write_csv("short.csv", "time [s],x [m]\n0,1\n0.1\n");
  const std::string e = error_of([&] { output::read_channels_csv(shortp); });
  EXPECT_TRUE(contains(e, shortp + ":3: 1 values; expected 2 (one per header column)")) << e;
  const std::string longp = write_csv("long.csv", "time [s],x [m]\n0,1,2\n");
  EXPECT_TRUE(contains(error_of([&] { output::read_channels_csv(longp); }), longp + ":2: 3 values; expected 2"));
  const std::string trailing = write_csv("trailing.csv", "time [s],x [m]\n0,1,\n");
  EXPECT_TRUE(contains(error_of([&] { output::read_channels_csv(trailing); }), trailing + ":2: 3 values"));
}

TEST(CsvReader, QuotedAndPaddedHeaderAndCellsAreTrimmed) {
  const std::string p = write_csv("quoted.csv", "\"time [s]\", \"head.acc [m/s^2]\" ,plain\r\n 0 ,\"1.5\",2\r\n");
  const output::ChannelTable t = output::read_channels_csv(p);
  ASSERT_EQ(t.channels.size(), 3u);
  EXPECT_EQ(t.channels[0].name, "time");
  EXPECT_EQ(t.channels[0].unit, "s");
  EXPECT_EQ(t.channels[1].name, "head.acc");
  EXPECT_EQ(t.channels[1].unit, "m/s^2");
  EXPECT_EQ(t.channels[2].name, "plain");
  EXPECT_EQ(t.channels[2].unit, "");
  ASSERT_EQ(t.rows(), 1);
  EXPECT_EQ(t.columns[1][0], 1.5);
  EXPECT_EQ(t.find("head.acc"), 1);
  EXPECT_EQ(t.find("nope"), -1);
}

TEST(CsvReader, CommentAndBlankLinesAreSkippedBeforeAndAfterTheHeader) {
  const std::string p = write_csv("comments.csv", "# rig 7, test 42\n\ntime,x\n# mid\n0,1\n\n  # indented\n1,2\n");
  const output::ChannelTable t = output::read_channels_csv(p);
  EXPECT_EQ(t.header_line, 3);
  ASSERT_EQ(t.rows(), 2);
  EXPECT_EQ(t.columns[1][1], 2.0);
  EXPECT_EQ(t.incomplete, "");
  const std::string bad = write_csv("comments_bad.csv", "# note\ntime,x\n# mid\n0,x\n");
  EXPECT_TRUE(contains(error_of([&] { output::read_channels_csv(bad); }), bad + ":4:"));  // real line numbers
}

TEST(CsvReader, IncompleteReasonIsKept) {
  const std::string p = write_csv("incomplete.csv", "time [s],x [m]\n0,1\n# INCOMPLETE: energy blow-up at t = 0.01\n");
  EXPECT_EQ(output::read_channels_csv(p).incomplete, "energy blow-up at t = 0.01");
  const std::string bare = write_csv("incomplete_bare.csv", "time [s],x [m]\n0,1\n# INCOMPLETE\n");
  EXPECT_FALSE(output::read_channels_csv(bare).incomplete.empty());
  EXPECT_TRUE(output::read_run_columns(p).incomplete);
}

TEST(CsvReader, EmptyOrHeaderOnlyFileIsAnError) {
  const std::string empty = write_csv("empty.csv", "");
  EXPECT_TRUE(contains(error_of([&] { output::read_channels_csv(empty); }), empty + ":1: empty file; expected a header"));
  const std::string comments = write_csv("only_comments.csv", "# nothing\n\n");
  EXPECT_TRUE(contains(error_of([&] { output::read_channels_csv(comments); }), "empty file"));
  const std::string header = write_csv("header_only.csv", "# note\ntime [s],x [m]\n");
  EXPECT_TRUE(contains(error_of([&] { output::read_channels_csv(header); }), header + ":2: a header but no data rows"));
  const std::string stopped = write_csv("stopped.csv", "time [s],x [m]\n# INCOMPLETE: interrupted by SIGINT\n");
  EXPECT_EQ(output::read_channels_csv(stopped).rows(), 0);  // a run stopped before its first sample
  EXPECT_TRUE(contains(error_of([] { output::read_channels_csv("/nonexistent/occusim.csv"); }), "No such file or directory"));
}

// The adapters get the same checks: a non-finite value is the same error for injury, compare, plot.
TEST(CsvReader, AdaptersShareTheChecks) {
  const std::string p = write_csv("adapters.csv", "time [s],x [m]\n0,1\n0.1,nan\n");
  const std::string expected = p + ":3: column 2 (\"x\"): not a finite number";
  EXPECT_TRUE(contains(error_of([&] { output::read_time_history_csv(p); }), expected));
  EXPECT_TRUE(contains(error_of([&] { compare::read_curve(p, "x"); }), expected));
  EXPECT_TRUE(contains(error_of([&] { output::read_run_columns(p); }), expected));

  const std::string ok = write_csv("adapters_ok.csv", "# measured\n\"time [ms]\",x [g]\n0,1\n1,2\n2,4\n");
  const compare::Curve c = compare::read_curve(ok, "x [g]", "time");
  EXPECT_EQ(c.time_unit, "ms");
  EXPECT_EQ(c.unit, "g");
  EXPECT_EQ(c.y, (std::vector<double>{1, 2, 4}));
  EXPECT_TRUE(contains(error_of([&] { compare::read_curve(ok, "y"); }), ok + ":2: no column \"y\""));
  const injury::TimeHistory h = output::read_time_history_csv(ok, "time", 1e-3);
  EXPECT_DOUBLE_EQ(h.dt, 1e-3);
  EXPECT_EQ(h.units[1], "g");
  const output::RunColumns r = output::read_run_columns(ok);
  EXPECT_EQ(r.column("x"), 1);
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.rows[2][1], 4.0);
  const std::string uneven = write_csv("uneven.csv", "time,x\n0,1\n1,2\n3,4\n");
  EXPECT_TRUE(contains(error_of([&] { output::read_time_history_csv(uneven); }), "not uniformly sampled"));
  const std::string back = write_csv("back.csv", "time,x\n0,1\n1,2\n1,4\n");
  EXPECT_TRUE(contains(error_of([&] { compare::read_curve(back, "x"); }), "is not after the previous one"));
}

}  // namespace
}  // namespace occusim
