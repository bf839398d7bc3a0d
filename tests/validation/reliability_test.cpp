// Reliability of `occusim run` end to end (issue 7; docs/reliability.md): a forced numerical blow-up
// exits 3 with partial output marked INCOMPLETE; SIGTERM stops a run at its next step with marked
// partial output and exit code 143, never an unmarked partial file; bad scenarios exit 2 with
// FILE:LINE:COL: key.path; two runs give bit-identical channels.csv and summary.json.
#include <gtest/gtest.h>

#include "../support/cli.hpp"
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace occusim {
namespace {

const fs::path kSource = OCCUSIM_SOURCE_DIR;

using test::Cmd;
using test::run_cli;
using test::slurp;

std::string last_line(const std::string& text) {
  const std::size_t end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const std::size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("occusim_reliability_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Every file in dir: a CSV must end with an INCOMPLETE line, summary.json must say complete: false,
// and no temporary (*.partial before issue 18, .NAME.XXXXXX since) may remain.
void expect_only_marked_partial_output(const fs::path& dir, const std::string& reason) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_NE(e.path().extension(), ".partial") << "partial file left behind: " << name;
    EXPECT_TRUE(name[0] != '.' || name == ".occusim.lock") << "temporary file left behind: " << name;
    if (e.path().extension() == ".csv") {
      const std::string last = last_line(slurp(e.path()));
      EXPECT_EQ(last.rfind("# INCOMPLETE: " + reason, 0), 0u) << name << " ends with " << last;
    }
  }
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["message"].get<std::string>().rfind(reason, 0), 0u) << summary["message"];
}

TEST(Reliability, ForcedBlowUpExitsThreeWithPartialMarkedOutput) {
  const fs::path dir = fresh_dir("blowup");
  const Cmd c = run_cli("run -q " + (kSource / "tests/data/scenarios/blowup.yaml").string() + " -o " + dir.string());
  EXPECT_EQ(c.exit_code, 3) << c.output;
  EXPECT_NE(c.output.find("t = "), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("ball"), std::string::npos) << c.output;  // the segment at fault
  EXPECT_NE(c.output.find("force element at fault: plane.floor."), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("contact stiffness too high for the step"), std::string::npos) << c.output;
  const std::string csv = slurp(dir / "channels.csv");
  // The ball falls 1 cm from rest: contact at t = sqrt(2 * 0.01 / 9.80665) = 45 ms, so the rows
  // before are kept (header + at least 40 rows) and the 200 ms run is cut short.
  const auto lines = std::count(csv.begin(), csv.end(), '\n');
  EXPECT_GT(lines, 1 + 40);
  EXPECT_LT(lines, 1 + 201);
  expect_only_marked_partial_output(dir, "");
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_NE(summary["outcome"], "completed");
  EXPECT_LT(summary["time"]["reached_s"].get<double>(), 0.2);
  fs::remove_all(dir);
}

// Starts the CLI without a shell, so that the signal goes to occusim itself.
pid_t spawn_cli(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(OCCUSIM_CLI));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(OCCUSIM_CLI, argv.data());
    ::_exit(127);
  }
  return pid;
}

TEST(Reliability, SigtermStopsTheRunWithMarkedPartialOutputAndExit143) {
  const fs::path dir = fresh_dir("sigterm");
  {
    std::ofstream(dir / "channels.csv") << "time [s]\n0\n";  // "previous results"
  }
  const pid_t pid =
      spawn_cli({"run", "-q", (kSource / "tests/data/scenarios/long_run.yaml").string(), "-o", dir.string()});
  ASSERT_GT(pid, 0);
  // Wait (up to 120 s; no timing is asserted) until the run has written output rows.
  // channels.csv is written as a hidden unique temporary, .channels.csv.XXXXXX (io::AtomicFile).
  const auto temporary = [&] {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().rfind(".channels.csv.", 0) == 0) return e.path();
    return fs::path();
  };
  fs::path partial;
  for (int i = 0; i < 1200; ++i) {
    partial = temporary();
    std::error_code ec;
    if (!partial.empty() && fs::file_size(partial, ec) > 300000) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_FALSE(partial.empty()) << "the run did not start writing";
  // The previous results are still there, untouched, while the run writes its own partial file.
  EXPECT_EQ(slurp(dir / "channels.csv"), "time [s]\n0\n");
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping cleanly";
  EXPECT_EQ(WEXITSTATUS(status), 143);
  expect_only_marked_partial_output(dir, "interrupted by SIGTERM at t = ");
  const std::string csv = slurp(dir / "channels.csv");
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 10);  // the rows computed so far are kept
  fs::remove_all(dir);
}

TEST(Reliability, BadScenariosExitTwoWithFileLineColumnAndPath) {
  const fs::path dir = fresh_dir("bad");
  const std::pair<const char*, const char*> cases[] = {
      {"negative_mass.yaml", ":7:"}, {"inertia_triangle.yaml", ":8:"}, {"pulse_over_1000g.yaml", ":5:"},
      {"unknown_top_key.yaml", ":2:"}, {"pulse_missing_csv.yaml", ":7:"}};
  for (const auto& [file, line] : cases) {
    const fs::path bad = kSource / "tests/data/bad" / file;
    const Cmd c = run_cli("run -q " + bad.string() + " -o " + dir.string());
    EXPECT_EQ(c.exit_code, 2) << file << "\n" << c.output;
    EXPECT_NE(c.output.find(bad.string() + line), std::string::npos) << c.output;
  }
  EXPECT_TRUE(fs::is_empty(dir));  // nothing written for a scenario that does not load
  fs::remove_all(dir);
}

TEST(Reliability, TwoRunsGiveBitIdenticalChannelsAndSummary) {
  const fs::path dir = fresh_dir("determinism");
  const std::string scenario = (kSource / "tests/data/scenarios/belted_50th.yaml").string();
  for (const char* sub : {"a", "b"}) {
    const Cmd c = run_cli("run -q " + scenario + " -o " + (dir / sub).string());
    ASSERT_EQ(c.exit_code, 0) << c.output;
  }
  EXPECT_EQ(slurp(dir / "a" / "channels.csv"), slurp(dir / "b" / "channels.csv"));
  auto a = nlohmann::json::parse(slurp(dir / "a" / "summary.json"));
  auto b = nlohmann::json::parse(slurp(dir / "b" / "summary.json"));
  a.erase("wall_time_s");  // the only value that may differ
  b.erase("wall_time_s");
  EXPECT_EQ(a.dump(), b.dump());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace occusim
