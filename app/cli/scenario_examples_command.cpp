// `styleirl scenario examples [--out DIR] [--scenario navigation|map|bombardment] [--max-iter N]
// [--patience N] [--no-learn] [--motions DIR...]`: remakes the bundled styles' examples by
// running their scripted controllers (core/scenario/controllers.h) from every start of the
// training environments, and learns each style's weights from them with Convex AL. Writes
// DIR/SCENARIO_STYLE.examples.json and DIR/SCENARIO_STYLE.style.json (default DIR:
// assets/styles/) and prints one JSON line per style.

#include <algorithm>
#include <fstream>

#include "app/cli/cli.h"
#include "app/cli/grid_world_example.h"
#include "app/cli/json_output.h"
#include "app/cli/scenario_options.h"
#include "core/learn/make_learner.h"
#include "core/scenario/controllers.h"
#include "core/scenario/examples.h"

namespace styleirl::cli {

namespace {

struct Training {
  ScenarioKind kind;
  std::vector<std::string> environments;  // file stems in assets/environments
  int steps;
  int slice = 0;  // > 0: each run cut into pieces of this many steps (Section 5.3)
};

const std::vector<Training>& trainings() {
  static const std::vector<Training> list = {
      {ScenarioKind::kNavigation, {"navigation"}, 30},
      {ScenarioKind::kMap, {"map_crates", "map_pillars_8m", "map_hurdles_10m"}, 90},
      {ScenarioKind::kBombardment, {"bombardment_corridor"}, 120, 30},
  };
  return list;
}

Status write_style(const std::string& path, const std::string& scenario, const std::string& style,
                   const LearningProblem& problem, const LearnerResult& r,
                   const std::vector<std::string>& trained_on) {
  std::ofstream f(path);
  if (!f) return Error{path + ": cannot open for writing"};
  f << "{\"format\": \"styleirl-style/1\", \"scenario\": " << json_string(scenario)
    << ", \"style\": " << json_string(style)
    << ", \"features\": " << json_strings(problem.feature_names())
    << ",\n \"weights\": " << json_array<double>(r.w)
    << ",\n \"distance\": " << json_number(r.distance) << ", \"iterations\": " << r.iterations
    << ", \"trained_on\": " << json_strings(trained_on) << "}\n";
  f.close();
  if (!f) return Error{path + ": writing failed"};
  return {};
}

// The run whole (slice 0), or cut into pieces of slice steps, each named "NAME piece K".
std::vector<std::pair<std::string, Trajectory>> pieces(const Trajectory& t, int slice,
                                                       const std::string& name) {
  if (slice <= 0) return {{name, t}};
  std::vector<std::pair<std::string, Trajectory>> out;
  for (size_t k = 0; k * slice < t.steps.size(); ++k) {
    Trajectory p;
    const size_t end = std::min(t.steps.size(), (k + 1) * slice);
    p.steps.assign(t.steps.begin() + static_cast<std::ptrdiff_t>(k * slice),
                   t.steps.begin() + static_cast<std::ptrdiff_t>(end));
    out.push_back({name + " piece " + std::to_string(k), std::move(p)});
  }
  return out;
}

}  // namespace

Status run_scenario_examples(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o =
      Options::parse(args, {"out", "scenario", "max-iter", "patience", "motions"}, {"no-learn"});
  if (!o) return Error{o.error()};
  Result<std::optional<std::string>> dir = o->single("out");
  if (!dir) return Error{dir.error()};
  const std::string out_dir = dir->value_or(default_assets_dir() + "/styles");
  Result<std::optional<std::string>> only = o->single("scenario");
  if (!only) return Error{only.error()};
  Result<int64_t> max_iter = o->integer("max-iter", 30, 1, 100000);
  if (!max_iter) return Error{max_iter.error()};
  Result<int64_t> patience = o->integer("patience", 10, 0, 100000);
  if (!patience) return Error{patience.error()};
  Result<std::shared_ptr<const ClipLibrary>> lib = library_from_options(*o);
  if (!lib) return Error{lib.error()};
  bool matched = false;
  for (const Training& tr : trainings()) {
    const std::string scenario = scenario_kind_name(tr.kind);
    if (only->has_value() && **only != scenario) continue;
    matched = true;
    std::vector<std::shared_ptr<const ScenarioMdp>> mdps;
    for (const std::string& name : tr.environments) {
      const std::string file = default_assets_dir() + "/environments/" + name + ".json";
      Result<Environment> env = load_environment(file);
      if (!env) return Error{env.error()};
      Result<std::shared_ptr<const ScenarioMdp>> m = build_scenario(*env, *lib);
      if (!m) return Error{file + ": " + m.error()};
      mdps.push_back(*m);
    }
    for (const std::string& style : scripted_styles(tr.kind)) {
      ExampleSet set;
      set.style = style;
      std::vector<Example> learning;
      for (const auto& m : mdps) {
        for (size_t i = 0; i < m->mdp().start_states().size(); ++i) {
          Result<Trajectory> t = run_scripted(*m, style, m->mdp().start_states()[i], tr.steps);
          if (!t) return Error{t.error()};
          const std::string name = m->environment().name + " start " + std::to_string(i);
          for (const auto& [piece, steps] : pieces(*t, tr.slice, name)) {
            set.examples.push_back(decode_trajectory(*m, steps, piece));
            // Learn from what the stored example encodes to (with the goal's stay steps).
            Result<Trajectory> stored = encode_example(*m, set.examples.back());
            if (!stored) return Error{stored.error()};
            learning.push_back({&m->mdp(), std::move(*stored), piece});
          }
        }
      }
      const std::string stem = out_dir + "/" + scenario + "_" + style;
      if (Status s = save_examples(set, stem + ".examples.json"); !s) return s;
      out << "{\"scenario\": " << json_string(scenario) << ", \"style\": " << json_string(style)
          << ", \"examples\": " << set.examples.size()
          << ", \"examples_file\": " << json_string(stem + ".examples.json");
      if (!o->flag("no-learn")) {
        Result<LearningProblem> problem = LearningProblem::create(std::move(learning));
        if (!problem) return Error{problem.error()};
        LearnerOptions options;
        options.stop.max_iterations = static_cast<int>(*max_iter);
        options.stop.patience = static_cast<int>(*patience);
        Result<std::unique_ptr<Learner>> learner =
            make_learner(Algorithm::kConvex, std::move(*problem), options);
        if (!learner) return Error{learner.error()};
        while ((*learner)->step()) {
        }
        const LearnerResult r = (*learner)->result();
        if (!r.error.empty()) return Error{scenario + " " + style + ": " + r.error};
        if (Status s = write_style(stem + ".style.json", scenario, style, (*learner)->problem(), r,
                                   tr.environments);
            !s) {
          return s;
        }
        out << ", \"style_file\": " << json_string(stem + ".style.json")
            << ", \"distance\": " << json_number(r.distance) << ", \"iterations\": " << r.iterations
            << ", \"seconds\": " << json_number(r.seconds);
      }
      out << "}\n";
    }
  }
  if (!matched) {
    return Error{"--scenario must be navigation, map or bombardment, got '" + **only + "'"};
  }
  return {};
}

}  // namespace styleirl::cli
