#include "occusim/output/csv_reader.hpp"

#include "occusim/io/files.hpp"
#include "occusim/io/text.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace occusim::output {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\"");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\"") - b + 1);
}

// Cells between commas, trimmed; a trailing comma gives a trailing empty cell.
std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

// "name [unit]" -> {name, unit}; a header without brackets has an empty unit. Control characters
// are escaped here, once (io::printable): names and units reach messages, tables and terminals.
sim::Channel parse_header_cell(const std::string& raw) {
  const std::string cell = io::printable(raw);
  const auto open = cell.rfind(" [");
  if (open == std::string::npos || cell.empty() || cell.back() != ']') return {cell, ""};
  return {cell.substr(0, open), cell.substr(open + 2, cell.size() - open - 3)};
}

// A comment line: keeps the reason of "# INCOMPLETE: reason" (a bare "# INCOMPLETE" still marks it).
void read_comment(const std::string& line, ChannelTable& t) {
  const std::string tag = "# INCOMPLETE";
  if (line.rfind(tag, 0) != 0) return;
  std::string reason = line.substr(tag.size());
  if (!reason.empty() && reason[0] == ':') reason.erase(0, 1);
  reason = trim(reason);
  t.incomplete = reason.empty() ? "no reason given" : io::printable(reason);
}

// A header name (already printable) in a message: at most 60 characters.
std::string shown(const std::string& name) { return name.size() <= 60 ? name : name.substr(0, 57) + "..."; }

void parse_row(const std::string& line, ChannelTable& t, const std::string& where) {
  const auto cells = split_cells(line);
  if (cells.size() != t.channels.size())
    throw std::runtime_error(where + ": " + std::to_string(cells.size()) + " values; expected " +
                             std::to_string(t.channels.size()) + " (one per header column)");
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::string& v = cells[c];
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !std::isfinite(x))
      throw std::runtime_error(where + ": column " + std::to_string(c + 1) + " (\"" + shown(t.channels[c].name) +
                               "\"): not a finite number; expected a finite number in every cell");
    t.columns[c].push_back(x);
  }
}

}  // namespace

int ChannelTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i].name == name) return static_cast<int>(i);
  return -1;
}

ChannelTable read_channels_csv(const std::string& path) {
  std::istringstream in(io::read_regular_file(path, io::kMaxDataBytes));  // no device, FIFO or directory
  ChannelTable t;
  std::string line;
  for (long n = 1; std::getline(in, line); ++n) {
    const std::string text = trim(line);
    if (text.empty()) continue;
    if (text[0] == '#') {
      read_comment(text, t);
      continue;
    }
    if (t.header_line == 0) {
      for (const auto& cell : split_cells(text)) t.channels.push_back(parse_header_cell(cell));
      t.columns.resize(t.channels.size());
      t.header_line = n;
      continue;
    }
    parse_row(line, t, path + ":" + std::to_string(n));
  }
  if (t.header_line == 0)
    throw std::runtime_error(path + ":1: empty file; expected a header row \"name [unit],...\" and rows of numbers");
  // A run that stopped before its first sample writes a header and "# INCOMPLETE:" only: readable,
  // and its reports say why it is empty. Without that mark a header alone is a truncated file.
  if (t.rows() == 0 && t.incomplete.empty())
    throw std::runtime_error(path + ":" + std::to_string(t.header_line) +
                             ": a header but no data rows; expected rows of numbers after it");
  return t;
}

}  // namespace occusim::output
