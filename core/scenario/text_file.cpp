#include "core/scenario/text_file.h"

#include <filesystem>
#include <fstream>
#include <system_error>

namespace styleirl::scenario_detail {

Result<std::string> read_text_file(const std::string& path, size_t max_bytes,
                                   const std::string& what_limit) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Error{path + ": is a directory, not a file"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open for reading"};
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<size_t>(in.gcount()));
    if (text.size() > max_bytes) return Error{path + ": larger than " + what_limit};
  }
  if (text.empty()) return Error{path + ": the file is empty"};
  return text;
}

Result<nlohmann::json> parse_json_text(const std::string& text, const std::string& prefix) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{prefix + "not valid JSON: " + e.what()};
  }
}

}  // namespace styleirl::scenario_detail
