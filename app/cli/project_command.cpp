// `styleirl project info FILE` and `styleirl project check FILE`: a `.styleirl` project
// (docs/formats.md, styleirl-project/1) read through app/project, its environments built, its
// examples replayed and its styles held against their scenarios' features
// (app/project/project_inspection.h).
//
// info prints one JSON line: {"project", "environments": [names], "examples": [{"name",
// "environment", "steps", "replays", "problem"?}], "styles": [{"name", "scenario", "weights"}],
// "problems", "warnings"}; it fails only on a project that does not read.
// check prints {"valid": true, "environments", "examples", "styles", "warnings"} and exits 0 for a
// valid project; for an invalid one it fails (exit 1) with its first problem, naming the item.

#include <QString>

#include "app/cli/cli.h"
#include "app/cli/isolated_import.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "app/cli/scenario_options.h"
#include "app/project/project_file.h"
#include "app/project/project_inspection.h"

namespace styleirl::cli {

namespace {

Result<std::string> project_argument(const std::vector<std::string>& args) {
  if (args.size() != 1 || args[0].rfind("--", 0) == 0) {
    return usage_error(args.empty() ? "name the project file" : "expected one project file");
  }
  return args[0];
}

Result<studio::ProjectInspection> inspect(const std::string& path) {
  studio::ProjectRead read = studio::read_project(QString::fromStdString(path));
  if (!read.ok) return Error{read.error.toStdString()};
  Result<studio::ProjectInspection> in = studio::inspect_project(read.data, isolated({}).load);
  if (!in) return Error{path + ": " + in.error()};
  return in;
}

}  // namespace

Status run_project_info(const std::vector<std::string>& args, std::ostream& out) {
  Result<std::string> path = project_argument(args);
  if (!path) return Error{path.error()};
  Result<studio::ProjectInspection> in = inspect(*path);
  if (!in) return Error{in.error()};
  const studio::ProjectContents& c = in->contents;
  std::vector<std::string> names;
  for (const Environment& e : c.environments) names.push_back(e.name);
  out << "{\"project\": " << json_string(*path) << ", \"environments\": " << json_strings(names)
      << ", \"examples\": [";
  for (size_t i = 0; i < in->examples.size(); ++i) {
    const studio::ExampleStatus& e = in->examples[i];
    out << (i ? ", " : "") << "{\"name\": " << json_string(e.name)
        << ", \"environment\": " << json_string(e.environment) << ", \"steps\": " << e.steps
        << ", \"replays\": " << (e.replays ? "true" : "false");
    if (!e.problem.empty()) out << ", \"problem\": " << json_string(e.problem);
    out << "}";
  }
  out << "], \"styles\": [";
  for (size_t i = 0; i < c.styles.size(); ++i) {
    const studio::ProjectStyle& s = c.styles[i];
    out << (i ? ", " : "") << "{\"name\": " << json_string(s.name)
        << ", \"scenario\": " << json_string(scenario_kind_name(s.scenario))
        << ", \"weights\": " << json_array<double>(s.weights) << "}";
  }
  out << "], \"problems\": " << json_strings(in->problems)
      << ", \"warnings\": " << json_strings(c.warnings) << "}\n";
  return {};
}

Status run_project_check(const std::vector<std::string>& args, std::ostream& out) {
  Result<std::string> path = project_argument(args);
  if (!path) return Error{path.error()};
  Result<studio::ProjectInspection> in = inspect(*path);
  if (!in) return Error{in.error()};
  if (!in->problems.empty()) {
    const size_t more = in->problems.size() - 1;
    return Error{*path + ": " + in->problems.front() +
                 (more ? " (and " + std::to_string(more) + " more problem" + (more > 1 ? "s" : "") +
                             ": see project info)"
                       : "")};
  }
  const studio::ProjectContents& c = in->contents;
  out << "{\"project\": " << json_string(*path)
      << ", \"valid\": true, \"environments\": " << c.environments.size()
      << ", \"examples\": " << c.examples.size() << ", \"styles\": " << c.styles.size()
      << ", \"warnings\": " << json_strings(c.warnings) << "}\n";
  return {};
}

}  // namespace styleirl::cli
