#include "occusim/output/run_reader.hpp"

#include "occusim/output/csv_reader.hpp"
#include "occusim/io/json.hpp"
#include "occusim/io/text.hpp"
#include "occusim/scenario/names.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace occusim::output {

namespace {

std::runtime_error file_error(const std::string& path, const std::string& what) {
  return std::runtime_error(path + ": " + what);
}

nlohmann::json read_json(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw file_error(path, "cannot read it (is this a run directory written by `occusim run`?)");
  return io::read_json_file(path);  // a regular file, nested no deeper than kMaxJsonDepth
}

scenario::PlotAxis axis_of(const nlohmann::json& j) {
  return {j.at("channel").get<std::string>(), j.at("label").get<std::string>(), j.at("unit").get<std::string>(),
          j.at("scale").get<double>()};
}

}  // namespace

int RunColumns::column(const std::string& channel) const {
  const auto it = index.find(channel);
  if (it == index.end()) throw std::runtime_error("no channel \"" + io::printable(channel) + "\" in channels.csv");
  return it->second;
}

// Row-major view of read_channels_csv's table (gnuplot data is written row by row).
RunColumns read_run_columns(const std::string& path) {
  const ChannelTable t = read_channels_csv(path);
  RunColumns c;
  for (std::size_t k = 0; k < t.channels.size(); ++k) c.index[t.channels[k].name] = static_cast<int>(k);
  c.rows.assign(static_cast<std::size_t>(t.rows()), std::vector<double>(t.columns.size()));
  for (std::size_t k = 0; k < t.columns.size(); ++k)
    for (std::size_t i = 0; i < t.columns[k].size(); ++i) c.rows[i][k] = t.columns[k][i];
  c.incomplete = !t.incomplete.empty();
  return c;
}

std::vector<scenario::PlotSpec> plots_from_json(const nlohmann::json& j, const std::string& source) {
  std::vector<scenario::PlotSpec> plots;
  try {
    for (const auto& p : j) {
      scenario::PlotSpec s{p.at("name").get<std::string>(), p.at("title").get<std::string>(), axis_of(p.at("x")), {}};
      for (const auto& y : p.at("y")) s.y.push_back(axis_of(y));
      if (!scenario::is_valid_name(s.name))  // it becomes a file name: the loader's rule, exactly
        throw file_error(source, "plot name \"" + io::printable(s.name) + "\" is not a valid name: " +
                                     std::string(scenario::kValidNameRule) + " (it becomes a file name)");
      plots.push_back(std::move(s));
    }
  } catch (const nlohmann::json::exception& e) {
    throw file_error(source, std::string("not in the plots.json schema (docs/examples.md): ") + e.what());
  }
  return plots;
}

std::vector<scenario::PlotSpec> read_plots_json(const std::string& path) { return plots_from_json(read_json(path), path); }

std::string run_title(const nlohmann::json& summary, const std::string& fallback) {
  if (summary.is_object() && summary.contains("title") && summary["title"].is_string() &&
      !summary["title"].get<std::string>().empty())
    return summary["title"].get<std::string>();
  return fallback;
}

RunDir read_run_dir(const std::string& dir) {
  RunDir r;
  r.dir = dir;
  r.plots = read_plots_json((fs::path(dir) / "plots.json").string());
  r.csv = read_run_columns((fs::path(dir) / "channels.csv").string());
  r.title = fs::path(dir).lexically_normal().filename().string();
  const fs::path summary = fs::path(dir) / "summary.json";
  if (fs::exists(summary)) r.title = run_title(read_json(summary.string()), r.title);
  if (r.csv.incomplete) r.title += " (INCOMPLETE)";  // a failed run must not pass for a complete one
  return r;
}

}  // namespace occusim::output
