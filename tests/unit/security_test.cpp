// Issue 18 (security and robustness), the command line's part: no text from a file runs as a
// command, output files are created and never followed, two runs cannot share an OUTDIR, a failed
// settle leaves no earlier run's files, hostile JSON and non-regular inputs are refused, and
// diagnostics show no raw control character or file content (docs/reliability.md). Each test
// fails on the code before issue 18 (commit 63ae30c).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../support/cli.hpp"
#include "../support/temp_dir.hpp"
#include "occusim/io/files.hpp"
#include "occusim/io/text.hpp"
#include "occusim/output/gnuplot_script.hpp"

namespace fs = std::filesystem;

namespace occusim {
namespace {

using test::Cmd;
using test::run_cli;
using test::slurp;

const std::string kScenarioDir = std::string(OCCUSIM_SOURCE_DIR) + "/tests/data/scenarios/";

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// A run of the small two-body scenario into DIR (exit 0).
void small_run(const fs::path& dir) {
  const Cmd c = run_cli("run -q " + kScenarioDir + "two_segments.yaml -o " + dir.string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
}

bool is_link(const fs::path& p) { return fs::is_symlink(fs::symlink_status(p)); }

// Hostile text for every free-text field of plots.json and summary.json: a backquoted command, a
// newline that would end the `set title` line and start a `system` command, both quote kinds, a
// backslash and a gnuplot macro.
std::string hostile(const fs::path& marker) {
  return "x `touch " + marker.string() + "` \"q\" 'p' \\ @m\nsystem 'touch " + marker.string() + "'";
}

TEST(Security, PlotTextsReachGnuplotAsDataOnly) {
  const fs::path dir = test::fresh_temp_dir();
  const fs::path marker = dir / "PWNED";
  for (const char* run : {"a", "b"}) {
    small_run(dir / run);
    auto plots = nlohmann::json::parse(slurp(dir / run / "plots.json"));
    ASSERT_FALSE(plots.empty());
    plots[0]["title"] = hostile(marker);
    plots[0]["x"]["label"] = hostile(marker);
    plots[0]["x"]["unit"] = hostile(marker);
    for (auto& y : plots[0]["y"]) y["label"] = y["unit"] = hostile(marker);
    write(dir / run / "plots.json", plots.dump());
    auto summary = nlohmann::json::parse(slurp(dir / run / "summary.json"));
    summary["title"] = hostile(marker) + run;
    write(dir / run / "summary.json", summary.dump());
  }
  const Cmd p = run_cli("plot -q " + (dir / "a").string() + " " + (dir / "b").string() + " -o " + (dir / "fig").string());
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_FALSE(fs::exists(marker)) << "a text of plots.json or summary.json ran a command";
  const std::string name = nlohmann::json::parse(slurp(dir / "a" / "plots.json"))[0]["name"];
  // The title is drawn literally, the newline shown as \n (the SVG's entities undone first).
  std::string svg = slurp(dir / "fig" / (name + ".svg"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}})
    svg = std::regex_replace(svg, std::regex(from), to);
  const std::string shown = "x `touch " + marker.string() + "` \"q\" 'p' \\ @m\\nsystem 'touch " + marker.string() + "'";
  EXPECT_NE(svg.find("<text>" + shown + "</text>"), std::string::npos) << "title";
  EXPECT_NE(svg.find(shown + "a: " + shown), std::string::npos) << "legend: run title, series label";
}

TEST(Security, GnuplotQuoteIsSingleQuotedData) {
  EXPECT_EQ(output::gnuplot_quote("a'b"), "'a''b'");
  EXPECT_EQ(output::gnuplot_quote("`ls` @x \\n"), "'`ls` @x \\n'");
  EXPECT_EQ(output::gnuplot_quote("l1\nl2\r\x1b[31m"), "'l1\\nl2\\r\\x1B[31m'");
}

TEST(Security, PrintableEscapesC0C1AndInvalidUtf8AndKeepsText) {
  EXPECT_EQ(io::printable("a\x1b[2Jb\x7f"), "a\\x1B[2Jb\\x7F");
  EXPECT_EQ(io::printable("\xc2\x9b" "31m"), "\\u009B31m");          // U+009B, CSI
  EXPECT_EQ(io::printable("\x9b" "31m \xff"), "\\x9B31m \\xFF");     // not UTF-8
  EXPECT_EQ(io::printable("Kraft \xc3\xa9 \xe2\x82\xac"), "Kraft \xc3\xa9 \xe2\x82\xac");  // é and € kept
  EXPECT_EQ(io::printable("\xed\xa0\x80"), "\\xED\\xA0\\x80");    // a UTF-16 surrogate is not UTF-8
  EXPECT_EQ(io::printable("a\xe2\x82"), "a\\xE2\\x82");              // truncated at the end
  EXPECT_EQ(io::printable("\xc0\xaf\xe0\x80\xaf"), "\\xC0\\xAF\\xE0\\x80\\xAF");  // overlong forms
  EXPECT_EQ(io::printable("\xf0\x9f\x98\x80"), "\xf0\x9f\x98\x80");  // U+1F600, four bytes, kept
  EXPECT_EQ(io::printable("\xf4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // beyond U+10FFFF
}

TEST(Security, PlotNameFromPlotsJsonMustBeAValidName) {
  const fs::path dir = test::fresh_temp_dir();
  small_run(dir / "a");
  const fs::path marker = dir / "X";
  auto plots = nlohmann::json::parse(slurp(dir / "a" / "plots.json"));
  for (const std::string& bad : std::vector<std::string>{"p';touch " + marker.string() + ";'", "../escape", ".hidden", "a/b", "a,b"}) {
    plots[0]["name"] = bad;
    write(dir / "a" / "plots.json", plots.dump());
    const Cmd p = run_cli("plot -q " + (dir / "a").string() + " -o " + (dir / "fig").string());
    EXPECT_EQ(p.exit_code, 1) << bad << ": " << p.output;
    EXPECT_NE(p.output.find("is not a valid name: use letters, digits, '_' and '-'"), std::string::npos) << p.output;
    EXPECT_FALSE(fs::exists(marker));
  }
  EXPECT_FALSE(fs::exists(dir / "escape.svg"));
}

// Symlinks planted where the old code wrote its fixed temporaries (NAME.partial) and at the final
// names: the run and the plot create their own files and leave every link's target untouched.
TEST(Security, OutputFilesAreCreatedNotFollowed) {
  const fs::path dir = test::fresh_temp_dir();
  const fs::path out = dir / "out", victim = dir / "victim.txt";
  fs::create_directories(out);
  write(victim, "precious\n");
  const std::vector<std::string> names{"channels.csv", "summary.json", "plots.json", "model.json", "report.html"};
  for (const auto& n : names) fs::create_symlink(victim, out / (n + ".partial"));
  fs::create_symlink(victim, out / "channels.csv");
  small_run(out);
  EXPECT_EQ(slurp(victim), "precious\n");
  for (const auto& n : names) {
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / n))) << n << " is not a new regular file";
    EXPECT_TRUE(is_link(out / (n + ".partial"))) << n;  // untouched, never written through
  }
  const std::string plot = nlohmann::json::parse(slurp(out / "plots.json"))[0]["name"];
  fs::create_directories(dir / "fig");
  fs::create_symlink(victim, dir / "fig" / (plot + ".svg"));
  const Cmd p = run_cli("plot -q " + out.string() + " -o " + (dir / "fig").string());
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_EQ(slurp(victim), "precious\n");
  EXPECT_FALSE(is_link(dir / "fig" / (plot + ".svg")));
  EXPECT_EQ(slurp(dir / "fig" / (plot + ".svg")).rfind("<?xml", 0), 0u);
  // A symlink planted as the lock file is refused, not followed.
  const fs::path out2 = dir / "out2";
  fs::create_directories(out2);
  fs::create_symlink(victim, out2 / ".occusim.lock");
  const Cmd c = run_cli("run -q " + kScenarioDir + "two_segments.yaml -o " + out2.string());
  EXPECT_EQ(c.exit_code, 1) << c.output;
  EXPECT_NE(c.output.find("cannot lock the output directory"), std::string::npos) << c.output;
  EXPECT_EQ(slurp(victim), "precious\n");
}

TEST(Security, OutputFilesGetTheUsualModeAndNoTemporaryIsLeft) {
  const fs::path dir = test::fresh_temp_dir();
  small_run(dir);
  const mode_t mask = ::umask(022);
  ::umask(mask);
  struct stat st {};
  ASSERT_EQ(::stat((dir / "summary.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666u & ~mask);
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    EXPECT_TRUE(n[0] != '.' || n == ".occusim.lock") << "temporary left behind: " << n;
  }
}

// Item 4: a second run into a directory another process holds exits 1 at once, naming that pid.
TEST(Security, SecondRunIntoALockedDirectoryIsRefused) {
  const fs::path dir = test::fresh_temp_dir();
  small_run(dir);
  const std::string before = slurp(dir / "channels.csv");
  {
    const io::DirectoryLock held(dir.string());  // this test process stands for the other run
    const Cmd c = run_cli("run -q " + kScenarioDir + "sled_50th.yaml -o " + dir.string());
    EXPECT_EQ(c.exit_code, 1) << c.output;
    EXPECT_NE(c.output.find("in use by another occusim run (pid " + std::to_string(::getpid()) + ")"), std::string::npos)
        << c.output;
    EXPECT_EQ(slurp(dir / "channels.csv"), before);  // nothing of the refused run was written
    const Cmd r = run_cli("report " + dir.string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("in use by another occusim run"), std::string::npos) << r.output;
    const Cmd p = run_cli("plot -q " + dir.string());  // figures into the run directory: locked too
    EXPECT_EQ(p.exit_code, 1) << p.output;
    EXPECT_NE(p.output.find("in use by another occusim run"), std::string::npos) << p.output;
  }
  small_run(dir);  // released with its holder
}

// Item 7: a run that fails while settling rewrites every output (marked), so nothing of the earlier
// run in the same OUTDIR is left beside it, and its report says why it is empty.
TEST(Security, FailedSettleLeavesNoStaleOutputs) {
  const fs::path dir = test::fresh_temp_dir();
  small_run(dir / "out");
  std::string blowup = slurp(kScenarioDir + "blowup.yaml");
  blowup += "settle: {duration: 0.2, damping: 1}\n";
  write(dir / "blowup_settle.yaml", blowup);
  const Cmd c = run_cli("run -q " + (dir / "blowup_settle.yaml").string() + " -o " + (dir / "out").string());
  ASSERT_EQ(c.exit_code, 3) << c.output;
  EXPECT_NE(c.output.find("settling failed"), std::string::npos) << c.output;
  const auto model = nlohmann::json::parse(slurp(dir / "out" / "model.json"));
  EXPECT_EQ(model.dump().find("torso"), std::string::npos) << "model.json of the earlier run left behind";
  EXPECT_NE(model.dump().find("ball"), std::string::npos);
  const auto summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["complete"], false);
  const std::string report = slurp(dir / "out" / "report.html");
  EXPECT_NE(report.find("settling failed"), std::string::npos) << "the report does not say why it is empty";
  EXPECT_EQ(report.find("Two bodies"), std::string::npos) << "report.html of the earlier run left behind";
  EXPECT_EQ(slurp(dir / "out" / "plots.json").find("torso"), std::string::npos);
}

// Item 11: JSON nested 100,000 deep is an error, not a stack overflow.
TEST(Security, DeeplyNestedJsonIsAnError) {
  const fs::path dir = test::fresh_temp_dir();
  small_run(dir);
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  write(dir / "plots.json", deep);
  Cmd c = run_cli("plot -q " + dir.string());
  EXPECT_EQ(c.exit_code, 1) << c.output.substr(0, 500);
  EXPECT_NE(c.output.find("nested deeper than"), std::string::npos) << c.output.substr(0, 500);
  write(dir / "summary.json", deep);
  c = run_cli("report " + dir.string());
  EXPECT_EQ(c.exit_code, 1) << c.output.substr(0, 500);
  EXPECT_NE(c.output.find("nested deeper than"), std::string::npos) << c.output.substr(0, 500);
}

// Found by fuzz/run_files_fuzz.cpp: a number beyond double (7e070042) made nlohmann-json throw
// out_of_range, not parse_error, and `occusim report` ended in std::terminate.
TEST(Security, JsonNumberOverflowIsAnError) {
  const fs::path dir = test::fresh_temp_dir();
  small_run(dir);
  write(dir / "summary.json", "{\"title\": 7e070042}");
  const Cmd c = run_cli("report " + dir.string());
  EXPECT_EQ(c.exit_code, 1) << c.output;
  EXPECT_NE(c.output.find("summary.json: not valid JSON"), std::string::npos) << c.output;
}

// Item 12: a device, FIFO or directory is refused at once, never read (timeout guards a hang).
TEST(Security, NonRegularInputsAreRefusedAtOnce) {
  const fs::path dir = test::fresh_temp_dir();
  const fs::path fifo = dir / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& input : {std::string("/dev/zero"), fifo.string()}) {
    const Cmd c = test::run_shell("timeout 20 " + std::string(OCCUSIM_CLI) + " check " + input);
    EXPECT_EQ(c.exit_code, 2) << input << ": " << c.output;
    EXPECT_NE(c.output.find("not a regular file"), std::string::npos) << c.output;
    const Cmd i = test::run_shell("timeout 20 " + std::string(OCCUSIM_CLI) + " injury " + input);
    EXPECT_EQ(i.exit_code, 1) << input << ": " << i.output;
    EXPECT_NE(i.output.find("not a regular file"), std::string::npos) << i.output;
  }
}

// Item 3: a CSV pulse that is not a CSV file is named with the column expected, never quoted; a
// key holding an ANSI escape or a newline is shown escaped.
TEST(Security, DiagnosticsEchoNoControlCharactersNorFileContents) {
  const fs::path dir = test::fresh_temp_dir();
  write(dir / "secret.txt", "root:SECRET-HASH-1234:19000:0:99999:7:::\nbin:SECRET-OTHER:1\n");
  write(dir / "csv_secret.yaml",
        "duration: 0.1\nsegments:\n  - {name: b, parent: vehicle, joint: {type: free}, mass: 1, inertia: [1, 1, 1]}\n"
        "vehicle:\n  pulse:\n    x: {unit: g, csv: secret.txt, column: ax}\n");
  Cmd c = run_cli("check " + (dir / "csv_secret.yaml").string());
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_EQ(c.output.find("SECRET"), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("secret.txt"), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("\"ax\""), std::string::npos) << c.output;
  write(dir / "csv_rows.yaml",
        "duration: 0.1\nsegments:\n  - {name: b, parent: vehicle, joint: {type: free}, mass: 1, inertia: [1, 1, 1]}\n"
        "vehicle:\n  pulse:\n    x: {unit: g, csv: rows.csv, column: ax}\n");
  write(dir / "rows.csv", "t,ax\n0,1\nSECRET-ROW,2\n");
  c = run_cli("check " + (dir / "csv_rows.yaml").string());
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_EQ(c.output.find("SECRET"), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("line 3"), std::string::npos) << c.output;
  write(dir / "escape.yaml", "duration: 0.1\n\"ti\\e[31mtle\\nforged: line\": x\n");
  c = run_cli("check " + (dir / "escape.yaml").string());
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_EQ(c.output.find('\x1b'), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("ti\\x1B[31mtle\\nforged: line"), std::string::npos) << c.output;
}

// Item 14's I/O part and --version.
TEST(Security, VersionAndIoErrorsWithTheirCause) {
  const Cmd v = run_cli("--version");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find(std::string("occusim ") + OCCUSIM_VERSION), std::string::npos) << v.output;
  const fs::path dir = test::fresh_temp_dir();
  write(dir / "h.csv", "time [s],x [g]\n0,0\n0.001,1\n0.002,0\n");
  const Cmd i = run_cli("injury " + (dir / "h.csv").string() + " --json " + (dir / "no" / "such" / "x.json").string());
  EXPECT_EQ(i.exit_code, 1) << i.output;
  EXPECT_NE(i.output.find("No such file or directory"), std::string::npos) << i.output;
}

}  // namespace
}  // namespace occusim
