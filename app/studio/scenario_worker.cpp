#include "app/studio/scenario_worker.h"

#include <chrono>
#include <cmath>
#include <limits>

#include <QThread>

#include "core/learn/blend.h"
#include "core/solve/rollout.h"
#include "core/util/parallel.h"

namespace styleirl::studio {

struct ScenarioWorker::Entry {
  // Not kept alive by the worker: when the cache and the views let the MDP go, so does this.
  std::weak_ptr<const ScenarioMdp> mdp;
  SolveWorkspace workspace;
  Solution last;
  bool warm = false;  // last holds a valid policy of mdp
};

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

QString q(const std::string& s) { return QString::fromStdString(s); }

uint64_t fnv1a(const Policy& policy) {
  uint64_t h = 1469598103934665603ull;
  for (int32_t a : policy) {
    h ^= static_cast<uint32_t>(a);
    h *= 1099511628211ull;
  }
  return h;
}

// The styles' weights, each in mdp's feature order, blended by the coefficients.
Result<std::vector<double>> request_weights(const PreviewRequest& r, const ScenarioMdp& mdp) {
  std::vector<std::vector<double>> styles;
  for (const StyleEntry& s : r.styles) {
    Result<std::vector<double>> w = weights_for(s, mdp.features());
    if (!w) return Error{w.error()};
    styles.push_back(std::move(*w));
  }
  return blend_weights(styles, r.coefficients);
}

// The value per map cell: the best over the clips and headings of the states in it.
void take_cell_values(const ScenarioMdp& mdp, const Solution& s, PreviewResult& out) {
  if (mdp.kind() != ScenarioKind::kMap) return;
  const Environment& env = mdp.environment();
  out.value_nx = static_cast<int>(std::ceil(env.size_x / env.grid.cell_m - 1e-9));
  out.value_nz = static_cast<int>(std::ceil(env.size_z / env.grid.cell_m - 1e-9));
  out.cell_values.assign(static_cast<size_t>(out.value_nx) * out.value_nz,
                         -std::numeric_limits<float>::infinity());
  for (StateId id = 0; id < mdp.mdp().num_states(); ++id) {
    if (mdp.is_goal(id)) continue;
    const ScenarioState st = mdp.decode(id);
    if (st.cell_x < 0 || st.cell_x >= out.value_nx || st.cell_z < 0 || st.cell_z >= out.value_nz) {
      continue;
    }
    float& v = out.cell_values[static_cast<size_t>(st.cell_z) * out.value_nx + st.cell_x];
    v = std::max(v, static_cast<float>(s.values[id]));
  }
}

// Rolls the solution out from the request's start and bakes it.
Status roll_out(const PreviewRequest& r, const ScenarioMdp& mdp, const Solution& s,
                PreviewResult& out) {
  const std::vector<StartPose>& starts = mdp.environment().starts;
  if (r.start < 0 || r.start >= static_cast<int>(starts.size())) {
    return Error{"start " + std::to_string(r.start + 1) + " is not one of the environment's " +
                 std::to_string(starts.size())};
  }
  Result<StateId> start = mdp.locate(starts[static_cast<size_t>(r.start)]);
  if (!start) return Error{"start " + std::to_string(r.start + 1) + ": " + start.error()};
  out.trajectory = record_policy(mdp.mdp(), s.policy, *start, r.steps);
  out.controller_path = mdp.poses(out.trajectory);
  Result<ClipPath> path = mdp.play(out.trajectory);
  if (!path) return Error{"the preview cannot be played: " + path.error()};
  for (size_t k = 0; k + 1 < out.controller_path.size(); ++k) {
    const Step& step = out.trajectory.steps[k];
    const int c = mdp.action_clip(step.state, step.action);
    out.clips.push_back(c >= 0 ? mdp.library_clip(c) : -1);
    out.steps.push_back(PreviewStep{c >= 0 ? q(mdp.clip(c).name) : QString(),
                                    mdp.decode(step.state), out.controller_path[k]});
  }
  std::vector<Eigen::Quaterniond> rotations(static_cast<size_t>(path->num_joints()));
  Eigen::Vector3d root;
  for (double t = 0;; t += 0.1) {
    path->pose(std::min(t, path->seconds()), rotations, root);
    out.root_path.emplace_back(static_cast<float>(root.x()), static_cast<float>(root.z()));
    if (t >= path->seconds()) break;
  }
  out.path = std::make_shared<const ClipPath>(std::move(*path));
  return {};
}

void replay_examples(const PreviewRequest& r, const ScenarioMdp& mdp, PreviewResult& out) {
  for (const NamedExample& e : r.examples) {
    Result<Trajectory> t = encode_example(mdp, e.example);
    out.replays[e.name] = t ? QString() : q(t.error());
    if (r.style.isEmpty() || e.style != r.style) continue;
    if (t) {
      out.example_paths.push_back(mdp.poses(*t));
    } else {
      out.example_problems << q(t.error());
    }
  }
}

}  // namespace

ScenarioWorker::Entry* ScenarioWorker::mdp_for(const PreviewRequest& r, PreviewResult& out) {
  Result<Environment> env = environment_of(r.environment);
  if (!env) {
    out.error = q(env.error());
    return nullptr;
  }
  Result<MdpCache::Built> got = cache_->get(*env, r.library, &cancel_->cancel);
  if (!got) {
    out.error = QStringLiteral("environment '%1': the MDP cannot be built: %2")
                    .arg(r.environment.name, q(got.error()));
    return nullptr;
  }
  out.mdp = got->mdp;
  out.built = got->built;
  out.build_seconds = got->seconds;
  // The solver's state for this MDP, kept beside the shared cache; that of MDPs gone is dropped.
  solves_.remove_if([](const std::shared_ptr<Entry>& e) { return e->mdp.expired(); });
  for (auto it = solves_.begin(); it != solves_.end(); ++it) {
    if ((*it)->mdp.lock() != got->mdp) continue;
    solves_.splice(solves_.begin(), solves_, it);
    return solves_.front().get();
  }
  auto entry = std::make_shared<Entry>();
  entry->mdp = got->mdp;
  solves_.push_front(entry);
  while (static_cast<int>(solves_.size()) > kSolveStates) solves_.pop_back();
  return entry.get();
}

void ScenarioWorker::preview(const PreviewRequest& r) {
  // Clear the flag before reading latest: a newer request that comes after this check sets it.
  cancel_->cancel.store(false);
  if (r.generation != cancel_->latest.load()) return;  // superseded before it began
  auto out = std::make_shared<PreviewResult>();
  out->generation = r.generation;
  out->environment = r.environment.name;
  out->label = r.label;
  out->work_thread = QThread::currentThreadId();
  auto finish = [&] { emit previewed(out); };
  if (!r.library) {
    out->error = tr("no motion library is loaded");
    return finish();
  }
  Entry* e = mdp_for(r, *out);
  if (!e) return finish();
  const ScenarioMdp& mdp = *out->mdp;
  Result<std::vector<double>> w = request_weights(r, mdp);
  if (!w) {
    out->error = q(w.error());
    return finish();
  }
  out->weights = *w;
  const auto t0 = Clock::now();
  SolveParams params;
  params.cancel = &cancel_->cancel;
  Status solved;
  {
    const ThreadCap cap(r.solver_threads);
    solved = solve_into(mdp.mdp(), out->weights, params, e->workspace, e->last, e->warm);
  }
  // A cancelled solve leaves a valid policy to start the next one from.
  e->warm = solved || is_cancelled(solved);
  if (!solved) {
    out->error = is_cancelled(solved) ? QStringLiteral("cancelled") : q(solved.error());
    return finish();
  }
  out->solve_seconds = since(t0);
  out->solve_iterations = e->last.iterations;
  out->policy_hash = fnv1a(e->last.policy);
  const auto t1 = Clock::now();
  if (Status s = roll_out(r, mdp, e->last, *out); !s) {
    out->error = QStringLiteral("%1 in %2: %3").arg(r.label, r.environment.name, q(s.error()));
    return finish();
  }
  out->bake_seconds = since(t1);
  replay_examples(r, mdp, *out);
  take_cell_values(mdp, e->last, *out);
  finish();
}

}  // namespace styleirl::studio
