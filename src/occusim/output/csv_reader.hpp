// The one reader of time-history CSV files: occusim's channels.csv (for `occusim report` and
// `occusim plot`), measured test data (`occusim injury`) and curves to compare (`occusim compare`)
// all go through read_channels_csv, so they all get the same checks.
//
// Format: a header row of names, each optionally followed by " [unit]"; then rows of numbers, one
// per header column. Cells are trimmed of spaces, tabs, CR and double quotes. Blank lines and lines
// starting with '#' are skipped, before and after the header; a "# INCOMPLETE: reason" line (written
// by CsvWriter when a run stops early) is kept as the table's `incomplete` reason.
#pragma once
#include <string>
#include <vector>

#include "occusim/sim/channels.hpp"

namespace occusim::output {

struct ChannelTable {
  std::vector<sim::Channel> channels;              // from the header "name [unit]"
  std::vector<std::vector<double>> columns;   // columns[c][row]
  std::string incomplete;                     // the reason of a "# INCOMPLETE:" line, else empty
  long header_line = 0;                       // line number of the header row (1-based)
  long rows() const { return columns.empty() ? 0 : static_cast<long>(columns[0].size()); }
  int find(const std::string& name) const;    // column index, -1 if absent
};

// Throws std::runtime_error("PATH:LINE: what is wrong, what was expected") on an unreadable file, a
// missing header, a header without data rows (unless marked "# INCOMPLETE:", a run that stopped
// before its first sample), a row whose width differs from the header's, or a
// value that is not a finite number.
ChannelTable read_channels_csv(const std::string& path);

}  // namespace occusim::output
