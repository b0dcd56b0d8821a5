// `styleirl motion starter [--out DIR]`: writes the bundled starter library of procedural
// clips (core/motion/starter_library.h), by default into the checkout's assets/motions/.

#include <filesystem>
#include <set>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "core/motion/generator/starter_library.h"

namespace styleirl::cli {

Status run_motion_starter(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"out"});
  if (!o) return Error{o.error()};
  Result<std::optional<std::string>> dir_option = o->single("out");
  if (!dir_option) return Error{dir_option.error()};
  const std::string dir = dir_option->value_or(STYLEIRL_ASSETS_DIR "/motions");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{dir + ": cannot create the directory: " + ec.message()};
  std::vector<std::string> written;
  if (Status s = write_starter_library(dir, &written); !s) return s;
  // .bvh files there that the generator no longer makes (left in place; say so).
  const std::set<std::string> made(written.begin(), written.end());
  std::vector<std::string> stale;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string p = (std::filesystem::path(dir) / entry.path().filename()).string();
    if (entry.path().extension() == ".bvh" && !made.count(p)) stale.push_back(p);
  }
  out << "{\"dir\": " << json_string(dir) << ", \"clips\": " << written.size() << ", \"stale\": [";
  for (size_t i = 0; i < stale.size(); ++i) out << (i ? ", " : "") << json_string(stale[i]);
  out << "]}\n";
  return {};
}

}  // namespace styleirl::cli
