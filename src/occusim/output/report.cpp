#include "occusim/output/report.hpp"

#include "occusim/io/files.hpp"
#include "occusim/io/json.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace occusim::output {

namespace fs = std::filesystem;

std::string escape_json_for_script(const std::string& json_text) {
  std::string out;
  out.reserve(json_text.size() + json_text.size() / 16);
  for (std::size_t i = 0; i < json_text.size(); ++i) {
    const char c = json_text[i];
    if (c == '<') out += "\\u003c";
    else if (c == '>') out += "\\u003e";
    else if (c == '&') out += "\\u0026";
    else if (c == '\xE2' && i + 2 < json_text.size() && json_text[i + 1] == '\x80' &&
             (json_text[i + 2] == '\xA8' || json_text[i + 2] == '\xA9')) {
      out += json_text[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";  // UTF-8 E2 80 A8 / E2 80 A9
      i += 2;
    } else
      out += c;
  }
  return out;
}

std::string report_html(const nlohmann::json& data) {
  // error_handler::replace: invalid UTF-8 from a scenario becomes U+FFFD instead of throwing.
  const std::string json_text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string html;
  html.reserve(json_text.size() + report_bundle_js().size() + report_bundle_css().size() + 1024);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
          "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
          "style-src 'unsafe-inline'; img-src data: blob:\">\n"
          "<title>occusim report</title>\n<style>\n";
  html += report_bundle_css();
  html += "\n</style>\n</head>\n<body>\n<div id=\"app\"><noscript>This report needs JavaScript.</noscript></div>\n"
          "<script type=\"application/json\" id=\"occusim-data\">";
  html += escape_json_for_script(json_text);
  html += "</script>\n<script>\n";
  html += report_bundle_js();
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

namespace {

nlohmann::json read_json_or_null(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec)) return nullptr;
  return io::read_json_file(p.string());  // a regular file, nested no deeper than kMaxJsonDepth
}


}  // namespace

std::string write_report(const std::string& rundir) {
  const fs::path dir(rundir);
  ReportInputs in;
  in.channels = read_channels_csv((dir / "channels.csv").string());
  in.summary = read_json_or_null(dir / "summary.json");
  in.plots = read_json_or_null(dir / "plots.json");
  in.model = read_json_or_null(dir / "model.json");
  const std::string path = (dir / "report.html").string();
  io::write_file_atomically(path, report_html(report_data(in)));
  return path;
}

}  // namespace occusim::output
