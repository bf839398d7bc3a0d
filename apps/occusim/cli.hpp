// Shared pieces of the occusim command line. Each subcommand lives in its own cmd_*.cpp and
// registers itself with one add_*() function called from main.cpp; its callback stores the exit
// code. Exit codes: 0 success, 1 usage or I/O error, 2 scenario error, 3 numerical failure,
// 128 + N stopped by signal N (130 SIGINT, 143 SIGTERM; partial output kept, marked INCOMPLETE).
#pragma once
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "occusim/scenario/scenario.hpp"
#include "occusim/scenario/work_estimate.hpp"

namespace occusim::cli {

constexpr int kExitOk = 0;
constexpr int kExitUsage = 1;
constexpr int kExitScenario = 2;
constexpr int kExitNumerical = 3;

// Loads a scenario; on error prints every diagnostic to stderr and returns nothing.
std::optional<scenario::Scenario> load_or_report(const std::string& file);

// Prints each limit the estimated work exceeds (scenario/work_estimate.hpp) as a diagnostic to
// stderr (as a warning with `force`). False when refused.
bool work_within_limits(const scenario::Scenario& sc, const scenario::WorkEstimate& w, bool force);

void add_run(CLI::App& app, int& exit_code);       // cmd_run.cpp
void add_check(CLI::App& app, int& exit_code);     // cmd_inspect.cpp
void add_channels(CLI::App& app, int& exit_code);  // cmd_inspect.cpp
void add_plot(CLI::App& app, int& exit_code);      // cmd_plot.cpp
void add_injury(CLI::App& app, int& exit_code);    // cmd_injury.cpp
void add_report(CLI::App& app, int& exit_code);    // cmd_report.cpp
void add_compare(CLI::App& app, int& exit_code);   // cmd_compare.cpp

}  // namespace occusim::cli
