// `occusim report RUNDIR`: (re)writes RUNDIR/report.html from the run's channels.csv, summary.json,
// plots.json and model.json (docs/report.md).
#include <exception>
#include <iostream>

#include "cli.hpp"
#include "occusim/io/files.hpp"
#include "occusim/output/report.hpp"

namespace occusim::cli {

void add_report(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("report", "Write RUNDIR/report.html (3D animation, plots, tables) from a run's output");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("rundir", *dir, "Output directory of `occusim run`")->required()->check(CLI::ExistingDirectory);
  cmd->callback([dir, &exit_code] {
    try {
      const io::DirectoryLock lock(*dir);  // not while a run writes into it (io/files.hpp)
      std::cout << "report: " << output::write_report(*dir) << "\n";
      exit_code = kExitOk;
    } catch (const std::exception& e) {
      std::cerr << "occusim report: " << e.what() << "\n";
      exit_code = kExitUsage;
    }
  });
}

}  // namespace occusim::cli
