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

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/project_inputs.h"
#include "app/cli/scenario_options.h"
#include "core/export/controller_file.h"
#include "core/motion/io/bvh_writer.h"
#include "core/motion/io/gltf_writer.h"
#include "core/solve/rollout.h"

namespace styleirl::cli {

namespace {

struct Prepared {
  ProjectInputs in;
  std::shared_ptr<const ScenarioMdp> mdp;
  std::string out;
};

Result<Prepared> prepare(const std::vector<std::string>& args, const std::set<std::string>& more,
                         Options& o) {
  std::set<std::string> valued = {"project", "style", "environment", "out"};
  valued.insert(more.begin(), more.end());
  Result<Options> parsed = Options::parse(args, valued);
  if (!parsed) return Error{parsed.error()};
  o = std::move(*parsed);
  Result<std::string> out = o.required("out");
  if (!out) return Error{out.error()};
  Result<ProjectInputs> in = read_project_inputs(o);
  if (!in) return Error{in.error()};
  Result<std::shared_ptr<const ScenarioMdp>> mdp = style_environment(*in, o);
  if (!mdp) return Error{mdp.error()};
  return Prepared{std::move(*in), *mdp, *out};
}

Result<Solution> solve_style(const Prepared& p) {
  Result<SolveParams> params = style_solve_params(p.in.style, *p.mdp);
  if (!params) return Error{params.error()};
  return solve(p.mdp->mdp(), p.in.style.weights, *params);
}

}  // namespace

Status run_export_weights(const std::vector<std::string>& args, std::ostream& out) {
  Options o;
  Result<Prepared> p = prepare(args, {}, o);
  if (!p) return Error{p.error()};
  Result<StyleWeights> w = style_weights(p->in, *p->mdp);
  if (!w) return Error{w.error()};
  if (Status s = save_style_weights(*w, p->out); !s) return s;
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
  Result<Solution> solved = solve_style(*p);
  if (!solved) return Error{solved.error()};
  const Controller c =
      make_controller(*p->mdp, solved->policy, p->in.style.weights, p->in.style.name);
  if (Status s = save_controller(c, p->out); !s) return s;
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(p->out, ec);
  out << "{\"style\": " << json_string(c.style)
      << ", \"environment\": " << json_string(c.environment.name)
      << ", \"states\": " << c.states.size() << ", \"clips\": " << c.clips.size()
      << ", \"landings\": " << c.landings.size() << ", \"starts\": " << c.starts.size()
      << ", \"bytes\": " << (ec ? 0 : bytes) << ", \"out\": " << json_string(p->out) << "}\n";
  return {};
}

Status run_export_motion(const std::vector<std::string>& args, std::ostream& out) {
  Options o;
  Result<Prepared> p = prepare(args, {"start", "steps"}, o);
  if (!p) return Error{p.error()};
  const std::string ext = std::filesystem::path(p->out).extension().string();
  if (ext != ".bvh" && ext != ".gltf" && ext != ".glb") {
    return usage_error("--out: name a .bvh, .gltf or .glb file");
  }
  const ScenarioMdp& m = *p->mdp;
  const int64_t starts = static_cast<int64_t>(m.mdp().start_states().size());
  Result<int64_t> start = o.integer("start", 0, 0, starts - 1);
  if (!start) return Error{start.error()};
  Result<int64_t> steps = o.integer("steps", 40, 1, 100000);
  if (!steps) return Error{steps.error()};
  Result<Solution> solved = solve_style(*p);
  if (!solved) return Error{solved.error()};
  const StateId s0 = m.mdp().start_states()[static_cast<size_t>(*start)];
  const Trajectory t = record_policy(m.mdp(), solved->policy, s0, static_cast<int>(*steps));
  Result<ClipPath> path = m.play(t);
  if (!path) return Error{path.error()};
  Motion take = path->motion();
  take.source = p->out;
  const Status saved = ext == ".bvh" ? save_bvh(take, p->out) : save_gltf(take, p->out);
  if (!saved) return saved;
  out << "{\"style\": " << json_string(p->in.style.name)
      << ", \"environment\": " << json_string(m.environment().name) << ", \"start\": " << *start
      << ", \"clips\": " << path->num_clips() << ", \"frames\": " << path->num_frames()
      << ", \"seconds\": " << json_number(path->seconds()) << ", \"out\": " << json_string(p->out)
      << "}\n";
  return {};
}

}  // namespace styleirl::cli
