// Streams channel rows to a CSV file that appears under its final name only when closed
// (written under a unique temporary name beside it, io::AtomicFile, renamed by finish()). A run that failed is still kept, with a last
// line "# INCOMPLETE: <reason>" so that it can never be mistaken for a complete one.
#pragma once
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "occusim/io/files.hpp"
#include "occusim/sim/channels.hpp"

namespace occusim::output {

class CsvWriter {
 public:
  // Creates the temporary file and writes the header row ("name [unit]" per column). Throws std::runtime_error.
  CsvWriter(std::string path, const std::vector<sim::Channel>& channels);
  ~CsvWriter() = default;  // an unfinished writer removes its temporary file
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void write_row(const std::vector<double>& row);  // shortest round-trip decimal of each value
  // Closes and renames into place; `incomplete_reason` non-empty appends the INCOMPLETE line.
  void finish(const std::string& incomplete_reason = "");
  // Closes and removes the partial file, leaving nothing (what the destructor does unfinished).
  void discard();
  long rows() const { return rows_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<io::AtomicFile> file_;  // null once finished or discarded
  std::vector<char> line_;  // reused buffer for one row
  long rows_ = 0;
};

}  // namespace occusim::output
