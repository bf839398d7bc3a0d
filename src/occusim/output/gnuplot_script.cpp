#include "occusim/output/gnuplot_script.hpp"

#include "occusim/io/text.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

namespace occusim::output {

namespace {

// At most this many points per curve (figures of a 10 kHz run stay small; 0.4 ms apart for 0.2 s).
constexpr std::size_t kMaxPoints = 500;

// Columns x, y1..yn of one run, each value * scale (plots.json: plotted value = value * scale),
// thinned to at most kMaxPoints + 1 rows: every step-th row and the last.
std::string data_text(const scenario::PlotSpec& plot, const RunDir& run) {
  std::vector<int> cols{run.csv.column(plot.x.channel)};
  std::vector<double> scales{plot.x.scale};
  for (const auto& y : plot.y) {
    cols.push_back(run.csv.column(y.channel));
    scales.push_back(y.scale);
  }
  std::string out;
  char buf[32];
  const auto write_row = [&](const std::vector<double>& row) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      std::snprintf(buf, sizeof buf, k ? " %.9g" : "%.9g", row[cols[k]] * scales[k]);
      out += buf;
    }
    out += '\n';
  };
  const auto& rows = run.csv.rows;
  const std::size_t step = std::max<std::size_t>(1, (rows.size() + kMaxPoints - 1) / kMaxPoints);
  for (std::size_t i = 0; i < rows.size(); i += step) write_row(rows[i]);
  if (!rows.empty() && (rows.size() - 1) % step != 0) write_row(rows.back());
  return out;
}

const scenario::PlotSpec* find_plot(const RunDir& run, const std::string& name) {
  for (const auto& p : run.plots)
    if (p.name == name) return &p;
  return nullptr;
}

std::string axis_label(const scenario::PlotAxis& a) { return a.label + " [" + a.unit + "]"; }

// One unit: "label [unit]" for a single series, "[unit]" for several; mixed units list each.
std::string y_label(const scenario::PlotSpec& plot) {
  std::set<std::string> units;
  for (const auto& y : plot.y) units.insert(y.unit);
  if (plot.y.size() == 1) return axis_label(plot.y[0]);
  if (units.size() == 1) return "[" + *units.begin() + "]";
  std::string s;
  for (const auto& y : plot.y) s += (s.empty() ? "" : ", ") + axis_label(y);
  return s;
}

std::string terminal(FigureFormat f) {
  return f == FigureFormat::Svg ? "set terminal svg size 800,500 dynamic font 'Sans,12' background rgb 'white'\n"
                                : "set terminal pngcairo size 1000,625 font 'Sans,11' background rgb 'white'\n";
}

}  // namespace

// Single quotes: gnuplot expands neither backquotes (command substitution) nor @macros nor
// backslash escapes inside them; the only special character is ' itself, written ''. Control
// characters are shown as C escapes (io::printable), so no text can end the line it is on.
std::string gnuplot_quote(const std::string& s) {
  std::string q = "'";
  for (char c : io::printable(s)) {
    if (c == '\'') q += '\'';
    q += c;
  }
  return q + "'";
}

GnuplotFigure gnuplot_figure(const scenario::PlotSpec& plot, const std::vector<const RunDir*>& runs,
                             const std::vector<std::string>& data_paths, const std::string& figure_path,
                             FigureFormat format) {
  GnuplotFigure fig;
  std::ostringstream s;
  s << terminal(format) << "set termoption noenhanced\n"
    << "set output " << gnuplot_quote(figure_path) << "\n"
    << "set title " << gnuplot_quote(plot.title) << "\n"
    << "set xlabel " << gnuplot_quote(axis_label(plot.x)) << "\n"
    << "set ylabel " << gnuplot_quote(y_label(plot)) << "\n"
    << "set grid\nset key below Left reverse\nset xzeroaxis lt -1\n";
  std::string curves;
  const bool several = runs.size() > 1;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const scenario::PlotSpec* own = find_plot(*runs[k], plot.name);  // each run's own channels
    if (!own) {
      fig.data.emplace_back();
      continue;
    }
    try {
      fig.data.push_back(data_text(*own, *runs[k]));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(runs[k]->dir + ": plot \"" + plot.name + "\": " + e.what());
    }
    for (std::size_t j = 0; j < own->y.size(); ++j) {
      const bool one = own->y.size() == 1;
      std::string legend = own->y[j].label;
      if (several) legend = one ? runs[k]->title : runs[k]->title + ": " + own->y[j].label;
      // One series: a colour per run. Several: a colour per series, a dash pattern per run.
      const std::size_t colour = one ? k + 1 : j + 1, dash = one ? 1 : k + 1;
      curves += (curves.empty() ? "plot " : ", \\\n     ") + gnuplot_quote(data_paths[k]) + " using 1:" +
                std::to_string(j + 2) + " with lines lw 2 lc " + std::to_string(colour) + " dt " +
                std::to_string(dash) + " title " + gnuplot_quote(legend);
      fig.legend.push_back(legend);
    }
  }
  if (curves.empty()) throw std::runtime_error("plot \"" + plot.name + "\": no run has it");
  s << curves << "\n";
  fig.script = s.str();
  return fig;
}

}  // namespace occusim::output
