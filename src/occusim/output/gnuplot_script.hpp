// The gnuplot input for one figure: a data file per run (x, then each series, already scaled) and
// the script that draws them with axes, units and a legend. `occusim plot` writes these to a
// temporary directory and runs gnuplot on the script (apps/occusim/cmd_plot.cpp).
#pragma once
#include <string>
#include <vector>

#include "occusim/output/run_reader.hpp"

namespace occusim::output {

enum class FigureFormat { Svg, Png };

struct GnuplotFigure {
  std::vector<std::string> data;  // data[k]: whitespace-separated columns for runs[k]
  std::string script;             // reads data files data_paths[k], writes the figure
  std::vector<std::string> legend;  // every series' legend text, in plot order (for messages/tests)
};

// The figure of `plot` (its title and axes) for every run: each run draws the series of its own
// plot of that name (so "belt_tension" overlays belt.lap.tension of one run and
// belt.lap_shoulder.tension of another); a run without that plot is left out (empty data[k]).
// Legend: the series labels for one run; with several, each run's title (": label" added when the
// plot has several series). Throws std::runtime_error when a run lacks one of its own channels.
GnuplotFigure gnuplot_figure(const scenario::PlotSpec& plot, const std::vector<const RunDir*>& runs,
                             const std::vector<std::string>& data_paths, const std::string& figure_path,
                             FigureFormat format);

// A gnuplot string literal that is data only: single-quoted, ' doubled, control characters escaped.
std::string gnuplot_quote(const std::string& s);

}  // namespace occusim::output
