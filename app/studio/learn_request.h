#pragma once
// What the learn worker is asked and what it answers, as values (queued signals copy them; the
// MDPs travel as shared_ptr<const ScenarioMdp> and are never copied).
//
// A request learns one style from examples in one or more built scenarios (Lee & Popovic 2010,
// Section 4.2): the selected features (a subset of the scenarios' features, all scenarios
// sharing their feature names), the tie-breaking priority, the algorithm and its limits.
// `warm` lets the worker continue its previous learner when only examples were added
// (Section 4.4, refinement; learn_session.h says when it can).

#include <memory>
#include <string>
#include <vector>

#include <QMetaType>
#include <QString>
#include <QStringList>

#include "core/learn/learner.h"
#include "core/learn/make_learner.h"
#include "core/scenario/examples.h"
#include "core/scenario/scenario_mdp.h"

namespace styleirl::studio {

// The examples recorded in one scenario.
struct ScenarioExamples {
  std::shared_ptr<const ScenarioMdp> mdp;
  std::vector<ScenarioExample> examples;
};

struct LearnRequest {
  int generation = 0;
  std::vector<ScenarioExamples> sets;
  std::vector<std::string> features;  // the selected names; empty: none (an error, named)
  std::vector<std::string> priority;  // tie-breaking order, names; others follow in index order
  Algorithm algorithm = Algorithm::kConvex;
  int max_iterations = 40;
  int patience = 0;                // iterations without a better best distance; 0: none
  double time_budget_seconds = 0;  // 0: none
  bool warm = true;                // continue the previous learner when only examples were added
  QString label;                   // the curve's name ("Convex AL", "warm re-learn")
};

// One iteration, posted as it ends (for the live plot).
struct LearnProgress {
  int generation = 0;
  QString curve;  // the request's label
  int iteration = 0;
  double distance = 0, best_distance = 0;
  int solves = 0;  // MDP solves so far in this learner (warm: counting from the re-learn)
  bool certified = false;
  quintptr thread = 0;  // the thread that stepped the learner (tests: never the UI's)
};

// The finished learning: the discovered policy nearest mu_E, or why there is none.
struct LearnOutcome {
  int generation = 0;
  QString curve;
  bool ok = false;
  QString message;  // the error or what is missing when !ok; a note otherwise
  QString algorithm;
  QStringList scenario_features;  // every feature of the scenario, in its order
  QStringList learned_features;   // the selected ones
  std::vector<double> weights;    // over scenario_features (0 for those not learned from)
  double distance = 0;
  int iterations = 0, best_iteration = 0;
  int solves = 0;  // in this request
  bool certified = false;
  QString stop;  // to_string(StopReason)
  bool cancelled = false;
  bool warm = false;      // continued the previous learner
  int kept_policies = 0;  // warm: the discovered policies it kept
  double seconds = 0;
  QStringList examples, environments;  // what it learned from
  quintptr thread = 0;
};

}  // namespace styleirl::studio

Q_DECLARE_METATYPE(styleirl::studio::LearnRequest)
Q_DECLARE_METATYPE(styleirl::studio::LearnProgress)
Q_DECLARE_METATYPE(styleirl::studio::LearnOutcome)
