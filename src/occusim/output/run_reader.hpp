// Reads back a run directory written by `occusim run` (channels.csv, summary.json, plots.json), for
// `occusim plot`. Throws std::runtime_error naming the file and what is wrong.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "occusim/scenario/scenario.hpp"

namespace occusim::output {

struct RunColumns {
  std::map<std::string, int> index;      // channel name (header without " [unit]") -> column
  std::vector<std::vector<double>> rows; // numeric rows; comment lines ("# INCOMPLETE: ...") skipped
  bool incomplete = false;               // the run stopped early (the CSV says so)
  // The column of a channel; throws std::runtime_error when absent.
  int column(const std::string& channel) const;
};

struct RunDir {
  std::string dir;
  std::string title;  // summary.json "title", else the directory name; " (INCOMPLETE)" added if so
  std::vector<scenario::PlotSpec> plots;  // plots.json
  RunColumns csv;     // channels.csv
};

// channels.csv through read_channels_csv (output/csv_reader.hpp): the same checks and errors.
RunColumns read_run_columns(const std::string& path);
std::vector<scenario::PlotSpec> read_plots_json(const std::string& path);
// The plots of plots.json's parsed text; SOURCE names it in errors. Plot names must pass
// scenario::is_valid_name (they become file names).
std::vector<scenario::PlotSpec> plots_from_json(const nlohmann::json& j, const std::string& source);
// summary.json's non-empty "title", else FALLBACK.
std::string run_title(const nlohmann::json& summary, const std::string& fallback);
RunDir read_run_dir(const std::string& dir);

}  // namespace occusim::output
