// occusim command line (CLI11). Each subcommand is one cmd_*.cpp file (see cli.hpp).
#include <exception>
#include <iostream>

#include "cli.hpp"

int main(int argc, char** argv) {
  using namespace occusim::cli;
  CLI::App app{"occusim " OCCUSIM_VERSION
               ": vehicle-occupant crash simulation (UCIN finite-segment model, Kane's method).\n"
               "Axes: SAE J211 (x forward, y right, z down); SI units. Exit codes: 0 ok, 1 usage/I-O error,\n"
               "2 scenario error (FILE:LINE:COL: key.path: message), 3 numerical failure (partial output kept),\n"
               "130/143 stopped by SIGINT/SIGTERM (partial output kept, marked INCOMPLETE)."};
  app.set_version_flag("--version", "occusim " OCCUSIM_VERSION);
  app.require_subcommand(1);
  int exit_code = kExitOk;
  add_run(app, exit_code);
  add_check(app, exit_code);
  add_channels(app, exit_code);
  add_plot(app, exit_code);
  add_injury(app, exit_code);
  add_report(app, exit_code);
  add_compare(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;  // --help and --version are 0; CLI11's own codes are not ours
  } catch (const std::exception& e) {
    std::cerr << "occusim: error: " << e.what() << "\n";
    return kExitUsage;
  }
  return exit_code;
}
