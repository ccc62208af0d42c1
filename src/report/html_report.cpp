#include "report/html_report.h"

#include <filesystem>

#include "io/image_io.h"

namespace pcphong {

namespace fs = std::filesystem;

void write_html_report(const std::string& dir, const nlohmann::json& data) {
  fs::create_directories(dir);
  write_text_file((fs::path(dir) / "index.html").string(), kReportIndexHtml);
  write_text_file((fs::path(dir) / "report.js").string(), kReportJs);
  write_text_file((fs::path(dir) / "report.css").string(), kReportCss);
  // "</" would end the script element in an HTML parser; JSON allows it escaped.
  std::string json = data.dump();
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.replace(at, 2, "<\\/");
  write_text_file((fs::path(dir) / "data.js").string(), "window.PCPHONG_DATA = " + json + ";\n");
}

void publish_directory(const std::string& partial_dir, const std::string& final_dir) {
  const fs::path old = fs::path(final_dir).string() + ".old";
  fs::remove_all(old);
  if (fs::exists(final_dir)) fs::rename(final_dir, old);
  fs::rename(partial_dir, final_dir);
  fs::remove_all(old);
}

}  // namespace pcphong
