#pragma once
// LearnSession: what the learn worker keeps between requests, and the learning itself. It runs
// on the worker's thread only (never the UI's); a run steps a core Learner (learner.h) and
// calls back after every iteration.
//
// Warm re-learn (Lee & Popovic 2010, Section 4.4): a request with `warm` continues the previous
// learner when it has the same scenarios (the same built objects), features, priority and
// algorithm, and its examples include every example the learner has: only the new examples are
// added (Learner::add_examples keeps every discovered policy and computes only the new
// examples' feature expectations), then learning resumes. Anything else learns from scratch.

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/studio/learn_request.h"

namespace styleirl::studio {

class LearnSession {
 public:
  using Progress = std::function<void(const LearnProgress&)>;

  // Learns; cancel (may be null) stops within one solve and keeps the best so far. A request
  // with no examples or no features gives an outcome that says what is missing.
  LearnOutcome run(const LearnRequest& request, const std::atomic<bool>* cancel,
                   const Progress& on_progress);

  // The number of examples the kept learner has (0 without one).
  size_t num_examples() const { return keys_.size(); }

 private:
  struct Setup;
  QString check(const LearnRequest& r) const;
  bool can_continue(const LearnRequest& r, const std::vector<std::string>& keys) const;
  QString start(const LearnRequest& r, const Setup& s, const std::atomic<bool>* cancel);

  // What identifies the learner kept.
  std::vector<const ScenarioMdp*> mdps_;
  std::vector<std::string> features_, priority_;
  Algorithm algorithm_ = Algorithm::kConvex;
  std::vector<std::string> keys_;  // one per example in the learner

  std::vector<std::shared_ptr<const ScenarioMdp>> scenarios_;  // keep the MDPs alive
  std::deque<Mdp> subsets_;            // the selected features' MDPs (stable addresses)
  std::vector<const Mdp*> learn_mdp_;  // per scenarios_ entry: the MDP the examples point to
  std::unique_ptr<Learner> learner_;
};

}  // namespace styleirl::studio
