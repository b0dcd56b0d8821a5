#include "core/mdp/mdp.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace styleirl {

size_t Mdp::array_bytes() const {
  return row_offsets_.size() * sizeof(uint64_t) + next_.size() * sizeof(StateId) +
         phi_.size() * sizeof(float) + start_states_.size() * sizeof(StateId);
}

std::vector<std::string> default_feature_names(int num_features) {
  std::vector<std::string> names;
  for (int k = 0; k < num_features; ++k) {
    std::string name = "f";  // (not "f" + to_string: GCC 12 warns falsely on that at -O3)
    name += std::to_string(k);
    names.push_back(std::move(name));
  }
  return names;
}

MdpBuilder::MdpBuilder(int num_features) : names_(default_feature_names(num_features)) {}

MdpBuilder::MdpBuilder(std::vector<std::string> feature_names) : names_(std::move(feature_names)) {}

void MdpBuilder::reserve(int64_t states, int64_t edges) {
  offsets_.reserve(static_cast<size_t>(states) + 1);
  next_.reserve(static_cast<size_t>(edges));
  phi_.reserve(static_cast<size_t>(edges) * names_.size());
}

int64_t MdpBuilder::add_state() {
  offsets_.push_back(next_.size());
  return num_states() - 1;
}

std::span<float> MdpBuilder::add_action(int64_t next) {
  assert(num_states() >= 1 && "add_state() before add_action()");
  if ((next < 0 || next > std::numeric_limits<StateId>::max()) && first_error_.empty()) {
    first_error_ = "state " + std::to_string(num_states() - 1) + ", action " +
                   std::to_string(next_.size() - offsets_[offsets_.size() - 2]) + ": next state " +
                   std::to_string(next) + " is out of range";
  }
  next_.push_back(static_cast<StateId>(next < 0 ? 0 : next));
  offsets_.back() = next_.size();
  const size_t k = names_.size();
  phi_.resize(phi_.size() + k);
  return {phi_.data() + phi_.size() - k, k};
}

void MdpBuilder::add_action(int64_t next, std::span<const float> phi) {
  assert(phi.size() == names_.size());
  std::span<float> out = add_action(next);
  std::copy(phi.begin(), phi.end(), out.begin());
}

void MdpBuilder::adopt_arrays(LargeVector<uint64_t> offsets, LargeVector<StateId> next,
                              LargeVector<float> phi) {
  offsets_ = std::move(offsets);
  next_ = std::move(next);
  phi_ = std::move(phi);
}

namespace {

// The shape checks that states added one by one satisfy by construction; adopted arrays may not.
Status check_array_shapes(const LargeVector<uint64_t>& offsets, size_t edges, size_t floats,
                          size_t k) {
  if (offsets.empty() || offsets.front() != 0) return Error{"the row offsets do not start at 0"};
  if (offsets.back() != edges) {
    return Error{"the row offsets end at " + std::to_string(offsets.back()) + ", but there are " +
                 std::to_string(edges) + " actions"};
  }
  if (floats != edges * k) {
    return Error{"there are " + std::to_string(floats) + " feature values, expected " +
                 std::to_string(edges * k) + " (actions x features)"};
  }
  for (size_t s = 0; s + 1 < offsets.size(); ++s) {
    if (offsets[s + 1] < offsets[s]) {
      return Error{"the row offsets decrease at state " + std::to_string(s)};
    }
  }
  return {};
}

}  // namespace

Result<Mdp> MdpBuilder::build() {
  // Leave the builder empty whatever happens.
  LargeVector<uint64_t> offsets = std::move(offsets_);
  LargeVector<StateId> next = std::move(next_);
  LargeVector<float> phi = std::move(phi_);
  std::vector<int64_t> starts = std::move(starts_);
  std::vector<std::string> names = std::move(names_);
  std::string first_error = std::move(first_error_);
  offsets_ = {0};
  next_.clear();
  phi_.clear();
  starts_.clear();
  names_.clear();
  first_error_.clear();

  const int64_t n = static_cast<int64_t>(offsets.size()) - 1;
  const size_t k = names.size();
  if (!first_error.empty()) return Error{first_error};
  if (Status shape = check_array_shapes(offsets, next.size(), phi.size(), k); !shape) {
    return Error{shape.error()};
  }
  if (k == 0) return Error{"the MDP has no features (feature_names is empty)"};
  if (k > 4096)
    return Error{"the MDP has " + std::to_string(k) + " features; at most 4096 are supported"};
  for (size_t f = 0; f < k; ++f) {
    if (names[f].empty()) return Error{"feature " + std::to_string(f) + " has an empty name"};
    for (size_t g = 0; g < f; ++g) {
      if (names[g] == names[f]) {
        return Error{"features " + std::to_string(g) + " and " + std::to_string(f) +
                     " are both named \"" + names[f] + "\""};
      }
    }
  }
  if (!(gamma_ > 0.0 && gamma_ < 1.0)) {
    return Error{"gamma must be in (0, 1), got " + std::to_string(gamma_)};
  }
  if (n < 1) return Error{"the MDP has no states"};
  if (n > static_cast<int64_t>(std::numeric_limits<StateId>::max())) {
    return Error{"the MDP has " + std::to_string(n) + " states; at most 2^32-1 are supported"};
  }
  for (int64_t s = 0; s < n; ++s) {
    if (offsets[s + 1] == offsets[s]) {
      return Error{"state " + std::to_string(s) + " has no actions"};
    }
  }
  for (int64_t s = 0; s < n; ++s) {
    for (uint64_t e = offsets[s]; e < offsets[s + 1]; ++e) {
      if (next[e] >= n) {
        return Error{"state " + std::to_string(s) + ", action " + std::to_string(e - offsets[s]) +
                     ": next state " + std::to_string(next[e]) + " is out of range (the MDP has " +
                     std::to_string(n) + " states)"};
      }
      for (size_t f = 0; f < k; ++f) {
        if (!std::isfinite(phi[e * k + f])) {
          return Error{"state " + std::to_string(s) + ", action " + std::to_string(e - offsets[s]) +
                       ": phi[" + std::to_string(f) + "] is not a finite number"};
        }
      }
    }
  }
  if (starts.empty()) return Error{"the MDP has no start states"};
  for (size_t i = 0; i < starts.size(); ++i) {
    if (starts[i] < 0 || starts[i] >= n) {
      return Error{"start state " + std::to_string(starts[i]) + " (entry " + std::to_string(i) +
                   ") is out of range (the MDP has " + std::to_string(n) + " states)"};
    }
  }

  Mdp mdp;
  mdp.num_features_ = static_cast<int>(k);
  mdp.gamma_ = gamma_;
  mdp.row_offsets_ = std::move(offsets);
  mdp.next_ = std::move(next);
  mdp.phi_ = std::move(phi);
  mdp.start_states_.assign(starts.begin(), starts.end());
  mdp.feature_names_ = std::move(names);
  return mdp;
}

}  // namespace styleirl
