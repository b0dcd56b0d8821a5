#include "app/studio/learn_session.h"

#include <algorithm>
#include <chrono>

#include <QCoreApplication>
#include <QThread>

#include "core/mdp/feature_subset.h"

namespace styleirl::studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("LearnSession", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }

quintptr this_thread() { return reinterpret_cast<quintptr>(QThread::currentThread()); }

// An example's identity: where it was recorded and everything it plays.
std::string example_key(const ScenarioExample& e) { return examples_to_json(ExampleSet{"", {e}}); }

}  // namespace

// The request's examples encoded, and the indices it learns from.
struct LearnSession::Setup {
  std::vector<int> features;  // indices into the scenarios' features, ascending
  std::vector<int> priority;  // indices into the selected features
  std::vector<std::string> keys;
  std::vector<std::pair<size_t, Trajectory>> steps;  // (set, trajectory) per example
  std::vector<std::string> sources;
  QStringList examples, environments;
};

QString LearnSession::check(const LearnRequest& r) const {
  size_t n = 0;
  for (const ScenarioExamples& s : r.sets) {
    if (!s.mdp) return tr("An environment of the request was not built.");
    n += s.examples.size();
  }
  if (n == 0) {
    return tr(
        "Nothing to learn from: this scenario has no examples yet. Record one (Drive "
        "mode, R) in one of its environments, or add examples to the project.");
  }
  if (r.features.empty()) {
    return tr("No features are selected: tick at least one feature the style is about.");
  }
  const std::vector<std::string>& names = r.sets.front().mdp->mdp().feature_names();
  for (const ScenarioExamples& s : r.sets) {
    if (s.mdp && s.mdp->mdp().feature_names() != names) {
      return tr("The environments %1 and %2 have different features; learn one scenario at a "
                "time.")
          .arg(q(r.sets.front().mdp->environment().name), q(s.mdp->environment().name));
    }
  }
  for (const std::string& f : r.features) {
    if (std::find(names.begin(), names.end(), f) == names.end()) {
      return tr("The scenario has no feature \"%1\".").arg(q(f));
    }
  }
  return {};
}

bool LearnSession::can_continue(const LearnRequest& r, const std::vector<std::string>& keys) const {
  if (!r.warm || !learner_ || learner_->stop_reason() == StopReason::kFailed) return false;
  std::vector<const ScenarioMdp*> mdps;
  for (const ScenarioExamples& s : r.sets) mdps.push_back(s.mdp.get());
  if (mdps != mdps_ || r.features != features_ || r.priority != priority_ ||
      r.algorithm != algorithm_) {
    return false;
  }
  std::vector<std::string> mine = keys_, theirs = keys;
  std::sort(mine.begin(), mine.end());
  std::sort(theirs.begin(), theirs.end());
  return std::includes(theirs.begin(), theirs.end(), mine.begin(), mine.end());
}

QString LearnSession::start(const LearnRequest& r, const Setup& s,
                            const std::atomic<bool>* cancel) {
  learner_.reset();
  keys_.clear();
  scenarios_.clear();
  subsets_.clear();
  learn_mdp_.clear();
  const size_t k_all = r.sets.front().mdp->mdp().feature_names().size();
  for (const ScenarioExamples& set : r.sets) {
    scenarios_.push_back(set.mdp);
    if (s.features.size() == k_all) {
      learn_mdp_.push_back(&set.mdp->mdp());
      continue;
    }
    Result<Mdp> sub = select_features(set.mdp->mdp(), s.features);
    if (!sub) return q(sub.error());
    subsets_.push_back(std::move(*sub));
    learn_mdp_.push_back(&subsets_.back());
  }
  std::vector<Example> examples;
  for (size_t i = 0; i < s.steps.size(); ++i) {
    examples.push_back({learn_mdp_[s.steps[i].first], s.steps[i].second, s.sources[i]});
  }
  Result<LearningProblem> problem = LearningProblem::create(std::move(examples));
  if (!problem) return q(problem.error());
  LearnerOptions options;
  options.stop.max_iterations = r.max_iterations;
  options.stop.patience = r.patience;
  options.stop.time_budget_seconds = r.time_budget_seconds;
  options.stop.cancel = cancel;
  options.oracle.solve.feature_priority = s.priority;
  Result<std::unique_ptr<Learner>> learner =
      make_learner(r.algorithm, std::move(*problem), options);
  if (!learner) return q(learner.error());
  learner_ = std::move(*learner);
  mdps_.clear();
  for (const ScenarioExamples& set : r.sets) mdps_.push_back(set.mdp.get());
  features_ = r.features;
  priority_ = r.priority;
  algorithm_ = r.algorithm;
  keys_ = s.keys;
  return {};
}

namespace {

// The request's examples encoded in their scenarios, its feature and priority indices; an
// error names the example that no longer replays.
QString make_setup(const LearnRequest& r, std::vector<int>& features, std::vector<int>& priority,
                   std::vector<std::string>& keys,
                   std::vector<std::pair<size_t, Trajectory>>& steps,
                   std::vector<std::string>& sources, QStringList& examples,
                   QStringList& environments) {
  const std::vector<std::string>& names = r.sets.front().mdp->mdp().feature_names();
  for (size_t k = 0; k < names.size(); ++k) {
    if (std::find(r.features.begin(), r.features.end(), names[k]) != r.features.end()) {
      features.push_back(static_cast<int>(k));
    }
  }
  for (const std::string& p : r.priority) {
    for (size_t j = 0; j < features.size(); ++j) {
      if (names[features[j]] == p) priority.push_back(static_cast<int>(j));
    }
  }
  for (size_t i = 0; i < r.sets.size(); ++i) {
    const ScenarioExamples& set = r.sets[i];
    if (!set.mdp) continue;
    const QString env = q(set.mdp->environment().name);
    if (!set.examples.empty()) environments << env;
    for (const ScenarioExample& e : set.examples) {
      Result<Trajectory> t = encode_example(*set.mdp, e);
      if (!t)
        return tr("Example \"%1\" no longer replays in %2: %3").arg(q(e.name), env, q(t.error()));
      steps.emplace_back(i, std::move(*t));
      keys.push_back(example_key(e));
      sources.push_back(set.mdp->environment().name + ", " + e.name);
      examples << q(e.name);
    }
  }
  return {};
}

}  // namespace

LearnOutcome LearnSession::run(const LearnRequest& r, const std::atomic<bool>* cancel,
                               const Progress& on_progress) {
  const auto t0 = std::chrono::steady_clock::now();
  LearnOutcome out;
  out.generation = r.generation;
  out.curve = r.label;
  out.algorithm = q(std::string(to_string(r.algorithm)));
  out.thread = this_thread();
  out.message = check(r);
  if (!out.message.isEmpty()) return out;
  Setup s;
  out.message =
      make_setup(r, s.features, s.priority, s.keys, s.steps, s.sources, s.examples, s.environments);
  if (!out.message.isEmpty()) return out;
  out.warm = can_continue(r, s.keys);
  if (out.warm) out.curve = tr("%1 (warm)").arg(r.label);
  int solves_before = 0;
  if (out.warm) {
    solves_before = learner_->oracle().solves();
    out.kept_policies = static_cast<int>(learner_->policies().size());
    std::vector<Example> more;
    std::vector<std::string> mine = keys_;
    for (size_t i = 0; i < s.keys.size(); ++i) {
      auto it = std::find(mine.begin(), mine.end(), s.keys[i]);
      if (it != mine.end()) {
        mine.erase(it);  // the learner has it
        continue;
      }
      more.push_back({learn_mdp_[s.steps[i].first], s.steps[i].second, s.sources[i]});
      keys_.push_back(s.keys[i]);
    }
    StopCriteria stop;
    stop.max_iterations = r.max_iterations;
    stop.patience = r.patience;
    stop.time_budget_seconds = r.time_budget_seconds;
    stop.cancel = cancel;
    Status st = learner_->set_stop_criteria(stop);
    if (st && !more.empty()) st = learner_->add_examples(std::move(more));
    if (!st) {
      learner_.reset();
      keys_.clear();
      out.message = q(st.error());
      return out;
    }
  } else if (QString e = start(r, s, cancel); !e.isEmpty()) {
    out.message = e;
    return out;
  }
  Learner& learner = *learner_;
  while (learner.step()) {
    const LearnerReport& rep = learner.last();
    LearnProgress p;
    p.generation = r.generation;
    p.curve = out.curve;
    p.iteration = rep.iteration;
    p.distance = rep.distance;
    p.best_distance = rep.best_distance;
    p.solves = learner.oracle().solves() - solves_before;
    p.certified = learner.result().certified;
    p.thread = this_thread();
    on_progress(p);
  }
  const LearnerResult res = learner.result();
  out.solves = learner.oracle().solves() - solves_before;
  out.stop = q(std::string(to_string(res.stop)));
  out.cancelled = res.stop == StopReason::kCancelled;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.examples = s.examples;
  out.environments = s.environments;
  for (const std::string& n : r.sets.front().mdp->mdp().feature_names()) {
    out.scenario_features << q(n);
  }
  for (int f : s.features) out.learned_features << out.scenario_features[f];
  if (res.w.empty()) {
    out.message = res.stop == StopReason::kFailed
                      ? tr("Learning failed: %1").arg(q(res.error))
                      : tr("Stopped (%1) before the first policy was solved.").arg(out.stop);
    if (res.stop == StopReason::kFailed) learner_.reset();
    return out;
  }
  out.ok = true;
  out.weights.assign(out.scenario_features.size(), 0.0);
  for (size_t j = 0; j < s.features.size(); ++j) out.weights[s.features[j]] = res.w[j];
  out.distance = res.distance;
  out.iterations = res.iterations;
  out.best_iteration = res.best_iteration;
  out.certified = res.certified;
  if (res.stop == StopReason::kFailed) {
    out.message = tr("Stopped by an error, keeping the best so far: %1").arg(q(res.error));
  }
  return out;
}

}  // namespace styleirl::studio
