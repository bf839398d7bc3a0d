// libFuzzer target over what `occusim plot` and `occusim report` read back from a run directory
// (docs/reliability.md "Fuzzing"): the input is split at its first NUL byte into a plots.json and
// a summary.json text. Each must parse (io::parse_json) or throw std::runtime_error; the plots are
// turned into gnuplot scripts, and every script must be data-safe: outside its single-quoted
// strings only the characters occusim itself writes, inside them no line break (so no text of a
// file can start a command, run a backquote or expand a macro). The same texts go through the
// report's data builder. A violated property aborts (a finding).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "occusim/io/json.hpp"
#include "occusim/output/gnuplot_script.hpp"
#include "occusim/output/report.hpp"

namespace {

// Characters the script generator writes outside quoted strings (commands, numbers, options).
bool script_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::string_view(" ,.:-_\\\n").find(c) != std::string_view::npos;
}

void check_script(const std::string& script) {
  bool quoted = false;
  for (std::size_t i = 0; i < script.size(); ++i) {
    const char c = script[i];
    if (c == '\'') {
      if (quoted && i + 1 < script.size() && script[i + 1] == '\'') {
        ++i;  // '' inside a string: a literal quote
        continue;
      }
      quoted = !quoted;
    } else if (quoted ? (c == '\n' || c == '\r') : !script_char(c)) {
      std::abort();
    }
  }
  if (quoted) std::abort();
}

// A run whose CSV has every channel the plots name, three rows.
occusim::output::RunDir run_for(const std::vector<occusim::scenario::PlotSpec>& plots, const std::string& title) {
  occusim::output::RunDir r;
  r.dir = "fuzz";
  r.title = title;
  r.plots = plots;
  for (const auto& p : plots) {
    r.csv.index.emplace(p.x.channel, static_cast<int>(r.csv.index.size()));
    for (const auto& y : p.y) r.csv.index.emplace(y.channel, static_cast<int>(r.csv.index.size()));
  }
  r.csv.rows.assign(3, std::vector<double>(r.csv.index.size(), 1.0));
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = text.find('\0');
  const std::string plots_text = text.substr(0, nul), summary_text = nul == std::string::npos ? "{}" : text.substr(nul + 1);
  try {
    const nlohmann::json plots_json = occusim::io::parse_json(plots_text, "plots.json");
    const nlohmann::json summary = occusim::io::parse_json(summary_text, "summary.json");
    occusim::output::ReportInputs in;
    in.summary = summary;
    in.plots = plots_json;
    try {
      (void)occusim::output::report_html(occusim::output::report_data(in));
    } catch (const std::exception&) {
      // a report of a malformed summary may be refused; it must not crash
    }
    const auto plots = occusim::output::plots_from_json(plots_json, "plots.json");
    const occusim::output::RunDir run = run_for(plots, occusim::output::run_title(summary, "fuzz"));
    const occusim::output::RunDir other = run_for(plots, run.title + " 2");
    for (const auto& p : plots) {
      for (const auto format : {occusim::output::FigureFormat::Svg, occusim::output::FigureFormat::Png}) {
        const auto fig = occusim::output::gnuplot_figure(p, {&run, &other}, {"/tmp/f.0.dat", "/tmp/f.1.dat"},
                                                         "/tmp/f.svg", format);
        check_script(fig.script);
      }
    }
  } catch (const std::runtime_error&) {
    // the expected outcome for bad input
  }
  return 0;
}
