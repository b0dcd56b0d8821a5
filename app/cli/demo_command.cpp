// `styleirl demo`: the quick-start job on the bundled example. Loads the example MDP and
// demonstrations through the interchange files, learns the style's weights from the examples
// with Convex AL (Lee & Popovic 2010, Algorithm 1), and shows the learned policy on the map with
// its feature expectations mu (Eq. 6) beside the examples' mu_E (Eq. 7).

#include <cmath>
#include <iomanip>

#include "app/cli/cli.h"
#include "app/cli/grid_world_example.h"
#include "app/cli/options.h"
#include "core/learn/make_learner.h"
#include "core/mdp/demonstrations_json.h"
#include "core/mdp/mdp_binary.h"
#include "core/solve/feature_expectations.h"
#include "core/solve/optimal_policy.h"

namespace styleirl::cli {

Status run_demo(const std::vector<std::string>& args, std::ostream& out) {
  Result<Options> o = Options::parse(args, {"assets"});
  if (!o) return Error{o.error()};
  Result<std::optional<std::string>> assets = o->single("assets");
  if (!assets) return Error{assets.error()};
  const std::string dir = assets->value_or(default_assets_dir());
  const std::string mdp_path = dir + "/examples/gridworld.mdp.json";
  const std::string demos_path = dir + "/examples/gridworld.demos.json";

  Result<Mdp> mdp = load_mdp(mdp_path);
  if (!mdp) return Error{mdp.error()};
  Result<Demonstrations> demos = load_demonstrations_json(demos_path);
  if (!demos) return Error{demos.error()};
  if (Status s = validate_demonstrations(*demos, *mdp, demos_path); !s) return s;
  Result<GridWorldExample> example = make_grid_world_example(dir);  // for the map layout
  if (!example) return Error{example.error()};
  if (example->world.mdp.num_states() != mdp->num_states()) {
    return Error{mdp_path + " does not match gridworld.map (run `styleirl example`)"};
  }

  Result<LearningProblem> problem =
      LearningProblem::create(make_examples(*mdp, *demos, demos_path));
  if (!problem) return Error{problem.error()};
  const std::vector<double> mu_e = problem->mu_expert();
  LearnerOptions options;
  options.stop.max_iterations = 50;
  Result<std::unique_ptr<Learner>> learner =
      make_learner(Algorithm::kConvex, std::move(problem).value(), options);
  if (!learner) return Error{learner.error()};
  out << "StyleIRL demo: " << mdp_path << "\n"
      << "  " << mdp->num_states() << " states, " << mdp->num_edges() << " actions, gamma "
      << mdp->gamma() << "; " << demos->trajectories.size() << " demonstration(s) of "
      << demos->trajectories.front().steps.size() << " steps\n\n";
  out << "Learning the style from " << demos_path << " with Convex AL:\n";
  while ((*learner)->step()) {
    const LearnerReport& r = (*learner)->last();
    out << "  iteration " << std::setw(2) << r.iteration << "  " << std::left << std::setw(7)
        << r.phase << std::right << "  |mu_E - mu(w)| = " << std::scientific << std::setprecision(3)
        << r.distance << "  best " << r.best_distance << std::defaultfloat << "\n";
  }
  if ((*learner)->stop_reason() == StopReason::kFailed) return Error{(*learner)->error()};
  const LearnerResult learned = (*learner)->result();
  out << "  stopped: " << to_string(learned.stop) << " after " << learned.iterations
      << " iterations, " << std::fixed << std::setprecision(3) << learned.seconds << " s\n\n"
      << std::defaultfloat;

  Result<Solution> sol = solve(*mdp, learned.w);
  if (!sol) return Error{sol.error()};
  const std::vector<double> mu =
      mean_policy_feature_expectations(*mdp, sol->policy, mdp->start_states());

  const GridWorld& world = example->world;
  out << "Learned weights w = (";
  for (size_t k = 0; k < learned.w.size(); ++k) {
    out << (k ? ", " : "") << mdp->feature_names()[k] << " " << std::setprecision(4)
        << learned.w[k];
  }
  out << ")\n  (the designer recorded the example with (";
  for (size_t k = 0; k < kExampleWeights.size(); ++k) {
    out << (k ? ", " : "") << kExampleWeights[k];
  }
  out << "); any w with the same optimal behaviour is an equally good answer)\n\n"
      << "The learned policy:\n";
  out << "  (o stay, ^ > v < move; # wall, ~ water, G goal; S marks the start below)\n\n";
  for (int r = 0; r < world.height; ++r) {
    out << "  ";
    for (int c = 0; c < world.width; ++c) {
      const int s = world.state_of_cell[r * world.width + c];
      const char cell = world.rows[r][c];
      if (s < 0) {
        out << "# ";
      } else {
        const char symbol = grid_action_symbol(world, static_cast<StateId>(s), sol->policy[s]);
        out << symbol << (cell == '~' ? '~' : cell == 'G' ? 'G' : cell == 'S' ? 'S' : ' ');
      }
    }
    out << "\n";
  }
  out << "\n  feature      mu_E (examples)   mu (learned policy)\n";
  double dist2 = 0.0;
  for (int k = 0; k < mdp->num_features(); ++k) {
    out << "  " << std::left << std::setw(12) << mdp->feature_names()[k] << std::right
        << std::setw(14) << std::setprecision(6) << mu_e[k] << std::setw(14) << mu[k] << "\n";
    dist2 += (mu_e[k] - mu[k]) * (mu_e[k] - mu[k]);
  }
  out << "  |mu_E - mu| = " << std::scientific << std::setprecision(3) << std::sqrt(dist2)
      << std::defaultfloat << " (the examples are " << kExampleSteps
      << " recorded steps; the policy's mu is the infinite discounted sum)\n";
  return {};
}

}  // namespace styleirl::cli
