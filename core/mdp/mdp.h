#pragma once
// Mdp: the compact, immutable compute form of a deterministic, finite Markov decision process
// (Lee & Popovic 2010, Section 4.1). Every state has an ordered list of actions; action a of
// state s is the edge e = row_offset(s) + a, with one next state next(e) and a feature vector
// Phi(s, a) of K floats. The reward of an edge under weights w is w . Phi (Eq. 5).
//
// Layout is CSR / structure of arrays, sized for millions of states and tens of millions of
// edges: row offsets (N+1 x uint64), next states (E x uint32), features (E x K floats, edge-major,
// so a reward sweep reads one contiguous stream).
//
// An Mdp is only made by MdpBuilder::build(), which validates it; every Mdp is therefore valid:
// N >= 1, every state has >= 1 action, every next state is < N, every feature is finite,
// 0 < gamma < 1, and at least one start state, each < N.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/util/large_allocator.h"
#include "core/util/result.h"

namespace styleirl {

using StateId = uint32_t;
using EdgeId = uint64_t;

class Mdp {
 public:
  int64_t num_states() const { return static_cast<int64_t>(row_offsets_.size()) - 1; }
  int64_t num_edges() const { return static_cast<int64_t>(next_.size()); }
  int num_features() const { return num_features_; }
  double gamma() const { return gamma_; }

  // Edges of state s are [first_edge(s), first_edge(s) + num_actions(s)).
  EdgeId first_edge(StateId s) const { return row_offsets_[s]; }
  int num_actions(StateId s) const {
    return static_cast<int>(row_offsets_[s + 1] - row_offsets_[s]);
  }
  StateId next(EdgeId e) const { return next_[e]; }
  std::span<const float> phi(EdgeId e) const {
    return {phi_.data() + e * static_cast<size_t>(num_features_),
            static_cast<size_t>(num_features_)};
  }

  std::span<const uint64_t> row_offsets() const { return row_offsets_; }
  std::span<const StateId> next_states() const { return next_; }
  std::span<const float> features() const { return phi_; }  // E x K, edge-major
  std::span<const StateId> start_states() const { return start_states_; }
  const std::vector<std::string>& feature_names() const { return feature_names_; }

  // Bytes held by the arrays above (what "the MDP's own arrays" means in benchmarks).
  size_t array_bytes() const;

 private:
  friend class MdpBuilder;
  Mdp() = default;

  int num_features_ = 0;
  double gamma_ = 0.9;
  LargeVector<uint64_t> row_offsets_;
  LargeVector<StateId> next_;
  LargeVector<float> phi_;
  std::vector<StateId> start_states_;
  std::vector<std::string> feature_names_;
};

// MdpBuilder: the editable form. Add states in order, each followed by its actions; then
// build() checks everything and moves the arrays into an Mdp without copying them.
// Call reserve() with the final sizes first when they are known, so large MDPs are built
// without reallocation (the peak memory of a build is then the MDP itself).
class MdpBuilder {
 public:
  explicit MdpBuilder(int num_features);
  MdpBuilder(std::vector<std::string> feature_names);

  void reserve(int64_t states, int64_t edges);
  void set_gamma(double gamma) { gamma_ = gamma; }
  void add_start_state(int64_t s) { starts_.push_back(s); }

  // Begins a new state; its actions are the add_action() calls that follow.
  // Returns the new state's index.
  int64_t add_state();
  // Adds an action to the newest state. phi must have num_features() entries.
  void add_action(int64_t next, std::span<const float> phi);
  // As add_action, but the caller writes the K features into the returned span.
  std::span<float> add_action(int64_t next);

  // Replaces every state and action added so far with whole arrays, as a reader of a binary
  // file has them: row offsets (N+1, starting at 0), next states (E), features (E x K,
  // edge-major). build() validates them as it validates states added one by one, and also
  // that the offsets start at 0, never decrease, and end at E, and that phi has E x K floats.
  void adopt_arrays(LargeVector<uint64_t> offsets, LargeVector<StateId> next,
                    LargeVector<float> phi);

  int num_features() const { return static_cast<int>(names_.size()); }
  int64_t num_states() const { return static_cast<int64_t>(offsets_.size()) - 1; }

  // Validates and returns the Mdp, or the first problem found, naming the state (and action).
  // The builder is empty afterwards either way.
  Result<Mdp> build();

 private:
  std::vector<std::string> names_;
  double gamma_ = 0.9;
  LargeVector<uint64_t> offsets_{0};
  LargeVector<StateId> next_;
  LargeVector<float> phi_;
  std::vector<int64_t> starts_;
  std::string first_error_;  // a problem seen while adding (reported by build())
};

// Default feature names f0..f{K-1}.
std::vector<std::string> default_feature_names(int num_features);

}  // namespace styleirl
