// `styleirl scenario evaluate [--scenario navigation|map|bombardment|floor] [--shipped]
// [--environment FILE...] [--styles DIR] [--steps N] [--max-iter N] [--patience N]
// [--motions DIR...]`: each bundled style, learned from its examples with Convex AL (or its
// shipped weights with --shipped), run on every environment its features apply to (navigation
// styles on navigation, map styles on maps, bombardment styles on corridors and floors),
// including those no example came from. One JSON line per (scenario, style, environment) with
// the signature statistics of core/scenario/statistics.h over a rollout from every start.

#include <algorithm>
#include <chrono>
#include <map>
#include <set>

#include "app/cli/cli.h"
#include "app/cli/grid_world_example.h"
#include "app/cli/json_output.h"
#include "app/cli/scenario_options.h"
#include "core/learn/make_learner.h"
#include "core/scenario/controllers.h"
#include "core/scenario/examples.h"
#include "core/scenario/statistics.h"
#include "core/solve/optimal_policy.h"
#include "core/solve/rollout.h"

namespace styleirl::cli {

namespace {

// The scenario whose styles apply to an environment of this kind.
ScenarioKind style_scenario(ScenarioKind kind) {
  return kind == ScenarioKind::kFloor ? ScenarioKind::kBombardment : kind;
}

int default_steps(ScenarioKind kind) {
  if (kind == ScenarioKind::kNavigation) return 30;
  return kind == ScenarioKind::kMap ? 90 : 40;
}

struct Style {
  std::vector<double> weights;
  std::set<std::string> trained_on;  // environment names
};

struct Setup {
  std::shared_ptr<const ClipLibrary> library;
  std::map<std::string, std::string> env_files;  // name -> file
  std::string styles_dir;
  bool shipped = false;
  int max_iter = 30, patience = 10;
};

Result<std::shared_ptr<const ScenarioMdp>> build_named(const Setup& s, const std::string& name) {
  auto it = s.env_files.find(name);
  if (it == s.env_files.end()) return Error{"no environment named '" + name + "'"};
  Result<Environment> env = load_environment(it->second);
  if (!env) return Error{env.error()};
  Result<std::shared_ptr<const ScenarioMdp>> m = build_scenario(*env, s.library);
  if (!m) return Error{it->second + ": " + m.error()};
  return *m;
}

// Learns a style from its examples file, in the environments the examples name.
Result<Style> learn_style(const Setup& s, const std::string& stem) {
  const std::string file = stem + ".examples.json";
  Result<ExampleSet> set = load_examples(file);
  if (!set) return Error{set.error()};
  Style style;
  for (const ScenarioExample& ex : set->examples) style.trained_on.insert(ex.environment);
  std::vector<std::shared_ptr<const ScenarioMdp>> mdps;
  std::vector<Example> learning;
  for (const std::string& name : style.trained_on) {
    Result<std::shared_ptr<const ScenarioMdp>> m = build_named(s, name);
    if (!m) return Error{file + ": " + m.error()};
    mdps.push_back(*m);
    EncodedExamples enc = encode_examples(**m, set->examples);
    if (!enc.problems.empty()) return Error{file + ": " + enc.problems.front()};
    for (Trajectory& t : enc.demos.trajectories) learning.push_back({&(*m)->mdp(), t, file});
  }
  Result<LearningProblem> problem = LearningProblem::create(std::move(learning));
  if (!problem) return Error{file + ": " + problem.error()};
  LearnerOptions options;
  options.stop.max_iterations = s.max_iter;
  options.stop.patience = s.patience;
  Result<std::unique_ptr<Learner>> learner =
      make_learner(Algorithm::kConvex, std::move(*problem), options);
  if (!learner) return Error{learner.error()};
  while ((*learner)->step()) {
  }
  const LearnerResult r = (*learner)->result();
  if (!r.error.empty()) return Error{file + ": " + r.error};
  style.weights = r.w;
  return style;
}

Result<Style> shipped_style(const std::string& stem, const ScenarioMdp& m) {
  Result<std::vector<double>> w = read_style_file(stem + ".style.json", m.mdp().feature_names());
  if (!w) return Error{w.error()};
  Style style{*w, {}};
  Result<ExampleSet> set = load_examples(stem + ".examples.json");
  if (set) {
    for (const ScenarioExample& ex : set->examples) style.trained_on.insert(ex.environment);
  }
  return style;
}

// The statistics over a rollout from every start (a map's stops at the goal): counts summed,
// shares and distances averaged, the least obstacle distance the least, the goal reached from
// every start.
Result<RolloutStatistics> evaluate_on(const ScenarioMdp& m, const std::vector<double>& w, int steps,
                                      int& total_steps) {
  RolloutStatistics sum;
  sum.goal_reached = true;
  sum.min_obstacle_distance_m = 1e300;
  Result<Solution> solved = solve(m.mdp(), w);
  if (!solved) return Error{m.environment().name + ": " + solved.error()};
  const auto& starts = m.mdp().start_states();
  for (StateId s0 : starts) {
    Trajectory t = record_policy(m.mdp(), solved->policy, s0, steps);
    for (size_t k = 0; k < t.steps.size(); ++k) {
      if (m.is_goal(t.steps[k].state)) {
        t.steps.resize(k);
        break;
      }
    }
    const RolloutStatistics r = rollout_statistics(m, t);
    total_steps += r.steps;
    const double n = static_cast<double>(starts.size());
    sum.direction_error_deg += r.direction_error_deg / n;
    sum.backward_share += r.backward_share / n;
    sum.mean_speed_mps += r.mean_speed_mps / n;
    sum.goal_reached = sum.goal_reached && r.goal_reached;
    sum.jump_over_count += r.jump_over_count;
    sum.facing_obstacle_share += r.facing_obstacle_share / n;
    sum.min_obstacle_distance_m = std::min(sum.min_obstacle_distance_m, r.min_obstacle_distance_m);
    sum.damage_count += r.damage_count;
    sum.moving_share += r.moving_share / n;
    sum.mean_bomb_distance_m += r.mean_bomb_distance_m / n;
  }
  return sum;
}

void print_line(std::ostream& out, const ScenarioMdp& m, const std::string& style, const Style& st,
                const RolloutStatistics& r, int steps, double seconds) {
  const std::string& env = m.environment().name;
  out << "{\"scenario\": " << json_string(scenario_kind_name(m.kind()))
      << ", \"style\": " << json_string(style) << ", \"environment\": " << json_string(env)
      << ", \"trained_on\": " << (st.trained_on.count(env) ? "true" : "false")
      << ", \"starts\": " << m.mdp().start_states().size() << ", \"steps\": " << steps;
  switch (m.kind()) {
    case ScenarioKind::kNavigation:
      out << ", \"direction_error_deg\": " << json_number(r.direction_error_deg)
          << ", \"backward_share\": " << json_number(r.backward_share)
          << ", \"mean_speed_mps\": " << json_number(r.mean_speed_mps);
      break;
    case ScenarioKind::kMap:
      out << ", \"goal_reached\": " << (r.goal_reached ? "true" : "false")
          << ", \"jump_over_count\": " << r.jump_over_count
          << ", \"facing_obstacle_share\": " << json_number(r.facing_obstacle_share)
          << ", \"min_obstacle_distance_m\": " << json_number(r.min_obstacle_distance_m);
      break;
    case ScenarioKind::kBombardment:
    case ScenarioKind::kFloor:
      out << ", \"damage_count\": " << r.damage_count
          << ", \"moving_share\": " << json_number(r.moving_share)
          << ", \"mean_bomb_distance_m\": " << json_number(r.mean_bomb_distance_m);
      break;
  }
  out << ", \"seconds\": " << json_number(seconds) << "}\n";
}

}  // namespace

Status run_scenario_evaluate(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(
      args, {"scenario", "environment", "styles", "steps", "max-iter", "patience", "motions"},
      {"shipped"});
  if (!o) return Error{o.error()};
  Result<std::optional<std::string>> only = o->single("scenario");
  if (!only) return Error{only.error()};
  if (only->has_value() && !parse_scenario_kind(**only)) {
    return Error{"--scenario must be navigation, map, bombardment or floor, got '" + **only + "'"};
  }
  Result<std::optional<std::string>> dir = o->single("styles");
  if (!dir) return Error{dir.error()};
  Result<int64_t> steps = o->integer("steps", 0, 0, 100000);
  Result<int64_t> max_iter = o->integer("max-iter", 30, 1, 100000);
  Result<int64_t> patience = o->integer("patience", 10, 0, 100000);
  for (const auto* r : {&steps, &max_iter, &patience}) {
    if (!*r) return Error{r->error()};
  }
  Setup setup;
  setup.styles_dir = dir->value_or(default_assets_dir() + "/styles");
  setup.shipped = o->flag("shipped");
  setup.max_iter = static_cast<int>(*max_iter);
  setup.patience = static_cast<int>(*patience);
  Result<std::shared_ptr<const ClipLibrary>> lib = library_from_options(*o);
  if (!lib) return Error{lib.error()};
  setup.library = *lib;
  // The environments evaluated on (--environment, else the shipped ones), and every known
  // environment by name (the shipped ones too), for the examples' training environments.
  std::vector<std::string> files = o->all("environment");
  const std::vector<std::string> shipped = shipped_environment_files(default_assets_dir());
  if (files.empty()) files = shipped;
  for (const std::vector<std::string>* list :
       {&shipped, const_cast<const std::vector<std::string>*>(&files)}) {
    for (const std::string& f : *list) {
      Result<Environment> env = load_environment(f);
      if (!env) return Error{env.error()};
      setup.env_files[env->name] = f;
    }
  }
  std::map<std::string, Style> learned;  // by style file stem
  bool any = false;
  for (const std::string& f : files) {
    Result<Environment> env = load_environment(f);
    if (!env) return Error{env.error()};
    if (only->has_value() && scenario_kind_name(env->kind) != **only) continue;
    Result<std::shared_ptr<const ScenarioMdp>> m = build_scenario(*env, setup.library);
    if (!m) return Error{f + ": " + m.error()};
    const ScenarioKind styles_of = style_scenario(env->kind);
    for (const std::string& style : scripted_styles(styles_of)) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::string stem = setup.styles_dir + "/" + scenario_kind_name(styles_of) + "_" + style;
      if (!learned.count(stem)) {
        Result<Style> st = setup.shipped ? shipped_style(stem, **m) : learn_style(setup, stem);
        if (!st) return Error{st.error()};
        learned[stem] = std::move(*st);
      }
      const Style& st = learned[stem];
      if (static_cast<int>(st.weights.size()) != (*m)->mdp().num_features()) {
        return Error{stem + ": " + std::to_string(st.weights.size()) + " weights, the scenario " +
                     std::to_string((*m)->mdp().num_features()) + " features"};
      }
      int total = 0;
      Result<RolloutStatistics> r = evaluate_on(
          **m, st.weights, *steps > 0 ? static_cast<int>(*steps) : default_steps(env->kind), total);
      if (!r) return Error{r.error()};
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      print_line(out, **m, style, st, *r, total, seconds);
      any = true;
    }
  }
  if (!any) return Error{"no environment of scenario '" + only->value_or("") + "' to evaluate on"};
  return {};
}

}  // namespace styleirl::cli
