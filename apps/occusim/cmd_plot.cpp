// `occusim plot RUNDIR [RUNDIR...] [-o DIR]`: draws the figures of plots.json with gnuplot (Debian
// gnuplot-nox; scripts/setup.sh installs it), one SVG (or PNG) per plot. With several run
// directories each figure overlays the runs (legend = each run's title), e.g. lap belt against
// lap and shoulder belt. gnuplot's scripts and data go to a temporary directory, removed after;
// gnuplot is spawned with an argument vector (no shell), and every text of plots.json reaches its
// script only as a single-quoted string (output::gnuplot_quote; docs/reliability.md).
// The gnuplot program is `gnuplot` on PATH, or $OCCUSIM_GNUPLOT.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>

#include "cli.hpp"
#include "occusim/io/files.hpp"
#include "occusim/io/text.hpp"
#include "occusim/output/gnuplot_script.hpp"
#include "occusim/output/run_reader.hpp"

namespace fs = std::filesystem;

namespace occusim::cli {

namespace {

struct PlotArgs {
  std::vector<std::string> runs;
  std::string outdir;
  std::string format = "svg";
  bool quiet = false;
};

// A directory under the system temp dir, removed when this goes out of scope.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "occusim-plot-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory in " + tmpl);
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string gnuplot_program() {
  const char* env = std::getenv("OCCUSIM_GNUPLOT");
  return env && *env ? env : "gnuplot";
}

// Runs PROGRAM SCRIPT with an argument vector (posix_spawnp: no shell ever sees a name or a
// text), stdin from /dev/null, stdout and stderr into LOG; throws with gnuplot's own messages when
// it fails or is missing.
void run_gnuplot(const fs::path& script, const fs::path& log) {
  const std::string prog = gnuplot_program();
  std::string script_arg = script.string();
  std::vector<char*> argv{const_cast<char*>(prog.c_str()), script_arg.data(), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int err = ::posix_spawnp(&pid, prog.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err == ENOENT || err == EACCES || err == ENOEXEC)
    throw std::runtime_error("cannot run gnuplot (\"" + prog + "\": " + std::strerror(err) +
                             "): install it with `apt-get install gnuplot-nox` (scripts/setup.sh does), or set "
                             "OCCUSIM_GNUPLOT to its path");
  if (err != 0) throw std::runtime_error("cannot run gnuplot (\"" + prog + "\"): " + std::strerror(err));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(io::errno_message("waiting for gnuplot"));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  const std::string how = WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                            : "signal " + std::to_string(WTERMSIG(status));
  std::string said = io::read_regular_file(log.string(), io::kMaxDataBytes);
  constexpr std::size_t kShown = 16384;  // gnuplot's last words are the error
  if (said.size() > kShown) said = "[...]" + said.substr(said.size() - kShown);
  throw std::runtime_error("gnuplot failed (" + how + ") on " + script.filename().string() + ":\n" + io::printable(said));
}

// Every plot name of the runs, first seen first (the first run's order, then any others').
std::vector<const scenario::PlotSpec*> plot_union(const std::vector<output::RunDir>& runs) {
  std::vector<const scenario::PlotSpec*> out;
  std::set<std::string> seen;
  for (const auto& r : runs)
    for (const auto& p : r.plots)
      if (seen.insert(p.name).second) out.push_back(&p);
  return out;
}

int plot(const PlotArgs& a) {
  if (a.runs.size() > 1 && a.outdir.empty()) {
    std::cerr << "occusim plot: several run directories overlay into one set of figures: give -o DIR\n";
    return kExitUsage;
  }
  const fs::path out = a.outdir.empty() ? fs::path(a.runs[0]) : fs::path(a.outdir);
  fs::create_directories(out);
  // Figures into a run directory (the default, or -o naming one): not while a run writes there,
  // and taken before the run's files are read (io::DirectoryLock). A directory of its own takes no
  // lock file (docs/figures/ would otherwise get one).
  std::optional<io::DirectoryLock> lock;
  for (const auto& d : a.runs) {
    std::error_code ec;
    if (!lock && fs::equivalent(out, d, ec)) lock.emplace(out.string());
  }
  std::vector<output::RunDir> runs;
  for (const auto& d : a.runs) runs.push_back(output::read_run_dir(d));
  std::vector<const output::RunDir*> ptrs;
  for (const auto& r : runs) ptrs.push_back(&r);
  const auto format = a.format == "png" ? output::FigureFormat::Png : output::FigureFormat::Svg;
  TempDir tmp;  // gnuplot reads and writes only here, under names made of numbers
  int index = 0;
  for (const scenario::PlotSpec* pp : plot_union(runs)) {
    const scenario::PlotSpec& p = *pp;  // p.name passed read_plots_json's name check
    const fs::path stem = tmp.path / ("figure-" + std::to_string(index++));
    std::vector<std::string> data_paths;
    for (std::size_t k = 0; k < runs.size(); ++k) data_paths.push_back(stem.string() + "." + std::to_string(k) + ".dat");
    const fs::path drawn = stem.string() + "." + a.format;
    const auto fig = output::gnuplot_figure(p, ptrs, data_paths, drawn.string(), format);
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (!fig.data[k].empty()) io::write_file_atomically(data_paths[k], fig.data[k]);
    const fs::path script = stem.string() + ".gp";
    io::write_file_atomically(script.string(), fig.script);
    run_gnuplot(script, stem.string() + ".log");
    // Into place as a new file (io::AtomicFile): a symlink planted at the figure's name is replaced, not followed.
    const fs::path figure = out / (p.name + "." + a.format);
    io::write_file_atomically(figure.string(), io::read_regular_file(drawn.string(), io::kMaxDataBytes));
    if (!a.quiet) std::cout << "occusim plot: " << figure.string() << "\n";
  }
  return kExitOk;
}

}  // namespace

void add_plot(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "plot", "Draw the figures of plots.json (SVG/PNG, gnuplot); several RUNDIRs overlay their runs");
  auto a = std::make_shared<PlotArgs>();
  cmd->add_option("rundirs", a->runs, "Run directories written by `occusim run`")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", a->outdir, "Figure directory (default: the run directory; required for several)");
  cmd->add_option("-f,--format", a->format, "svg or png")->check(CLI::IsMember({"svg", "png"}))->capture_default_str();
  cmd->add_flag("-q,--quiet", a->quiet, "Do not list the figures written");
  cmd->callback([a, &exit_code] {
    try {
      exit_code = plot(*a);
    } catch (const std::exception& e) {
      std::cerr << "occusim plot: " << e.what() << "\n";
      exit_code = kExitUsage;
    }
  });
}

}  // namespace occusim::cli
