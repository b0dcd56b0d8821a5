// The `export` commands: what a project's style becomes for a game or an animator's tools.
//   export weights --project FILE --style NAME [--environment NAME] --out FILE.json
//     the style's reward weights (styleirl-style-weights/1, core/export/style_weights.h)
//   export controller --project FILE --style NAME [--environment NAME] --out FILE.json
//     the style's policy in an environment (styleirl-controller/1, core/export/controller_file.h)
//   export motion --project FILE --style NAME [--environment NAME] [--start I] [--steps N]
//     --out FILE.bvh|FILE.gltf|FILE.glb
//     the preview's motion: the controller rolled out and baked (ClipPath), as scenario play
// Each prints one JSON line saying what it wrote.

#include <filesystem>

#include <QString>

#include "app/cli/cli.h"
#include "app/cli/isolated_import.h"
#include "app/cli/json_output.h"
#include "app/cli/options.h"
#include "app/project/project_exports.h"
#include "app/project/project_file.h"

namespace styleirl::cli {

namespace {

struct Prepared {
  studio::ExportSource source;
  std::string out;
};

// --project, --style, --environment and --out (required), plus the options in more.
Result<Prepared> prepare(const std::vector<std::string>& args, const std::set<std::string>& more,
                         Options& o) {
  std::set<std::string> valued = {"project", "style", "environment", "out"};
  valued.insert(more.begin(), more.end());
  Result<Options> parsed = Options::parse(args, valued);
  if (!parsed) return Error{parsed.error()};
  o = std::move(*parsed);
  Result<std::string> out = o.required("out");
  if (!out) return Error{out.error()};
  Result<std::string> project = o.required("project");
  if (!project) return Error{project.error()};
  Result<std::string> style = o.required("style");
  if (!style) return Error{style.error()};
  Result<std::optional<std::string>> env = o.single("environment");
  if (!env) return Error{env.error()};
  studio::ProjectRead read = studio::read_project(QString::fromStdString(*project));
  if (!read.ok) return Error{read.error.toStdString()};
  Result<studio::ExportSource> source =
      studio::prepare_export(read.data, *style, env->value_or(""), isolated({}).load);
  if (!source) return Error{*project + ": " + source.error()};
  return Prepared{std::move(*source), *out};
}

}  // namespace

Status run_export_weights(const std::vector<std::string>& args, std::ostream& out) {
  Options o;
  Result<Prepared> p = prepare(args, {}, o);
  if (!p) return Error{p.error()};
  Result<StyleWeights> w = studio::export_weights(p->source, p->out);
  if (!w) return Error{w.error()};
  out << "{\"style\": " << json_string(w->style)
      << ", \"scenario\": " << json_string(scenario_kind_name(w->scenario))
      << ", \"features\": " << w->features.size() << ", \"gamma\": " << json_number(w->gamma)
      << ", \"out\": " << json_string(p->out) << "}\n";
  return {};
}

Status run_export_controller(const std::vector<std::string>& args, std::ostream& out) {
  Options o;
  Result<Prepared> p = prepare(args, {}, o);
  if (!p) return Error{p.error()};
  Result<Controller> c = studio::export_controller(p->source, p->out);
  if (!c) return Error{c.error()};
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(p->out, ec);
  out << "{\"style\": " << json_string(c->style)
      << ", \"environment\": " << json_string(c->environment.name)
      << ", \"states\": " << c->states.size() << ", \"clips\": " << c->clips.size()
      << ", \"landings\": " << c->landings.size() << ", \"starts\": " << c->starts.size()
      << ", \"bytes\": " << (ec ? 0 : bytes) << ", \"out\": " << json_string(p->out) << "}\n";
  return {};
}

Status run_export_motion(const std::vector<std::string>& args, std::ostream& out) {
  Options o;
  // The extension is usage, found before the project is read.
  Result<Options> early =
      Options::parse(args, {"project", "style", "environment", "out", "start", "steps"});
  if (early && early->has("out")) {
    Result<std::optional<std::string>> file = early->single("out");
    const std::string ext =
        file ? std::filesystem::path(file->value_or("")).extension().string() : ".bvh";
    if (ext != ".bvh" && ext != ".gltf" && ext != ".glb") {
      return usage_error("--out: name a .bvh, .gltf or .glb file");
    }
  }
  Result<Prepared> p = prepare(args, {"start", "steps"}, o);
  if (!p) return Error{p.error()};
  const int64_t starts = static_cast<int64_t>(p->source.mdp->mdp().start_states().size());
  Result<int64_t> start = o.integer("start", 0, 0, starts - 1);
  if (!start) return Error{start.error()};
  Result<int64_t> steps = o.integer("steps", 40, 1, 100000);
  if (!steps) return Error{steps.error()};
  Result<studio::MotionExport> m =
      studio::export_motion(p->source, static_cast<int>(*start), static_cast<int>(*steps), p->out);
  if (!m) return Error{m.error()};
  out << "{\"style\": " << json_string(p->source.style.name)
      << ", \"environment\": " << json_string(p->source.mdp->environment().name)
      << ", \"start\": " << *start << ", \"clips\": " << m->clips << ", \"frames\": " << m->frames
      << ", \"seconds\": " << json_number(m->seconds) << ", \"out\": " << json_string(p->out)
      << "}\n";
  return {};
}

}  // namespace styleirl::cli
