#include "occusim/output/csv_writer.hpp"

#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "occusim/io/text.hpp"

namespace occusim::output {

CsvWriter::CsvWriter(std::string path, const std::vector<sim::Channel>& channels)
    : path_(std::move(path)), file_(std::make_unique<io::AtomicFile>(path_)) {
  std::string header;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    if (i) header += ',';
    header += channels[i].header();
  }
  header += '\n';
  std::fputs(header.c_str(), file_->stream());
  line_.resize(32 * channels.size() + 2);
}

void CsvWriter::discard() { file_.reset(); }

void CsvWriter::write_row(const std::vector<double>& row) {
  char* p = line_.data();
  char* end = line_.data() + line_.size();
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i) *p++ = ',';
    p = std::to_chars(p, end, row[i]).ptr;
  }
  *p++ = '\n';
  std::fwrite(line_.data(), 1, static_cast<std::size_t>(p - line_.data()), file_->stream());
  ++rows_;
}

void CsvWriter::finish(const std::string& incomplete_reason) {
  if (!file_) throw std::runtime_error("cannot write " + path_ + ": already closed");
  if (!incomplete_reason.empty())
    std::fprintf(file_->stream(), "# INCOMPLETE: %s\n", io::printable(incomplete_reason).c_str());
  const auto file = std::move(file_);
  file->commit();
}

}  // namespace occusim::output
