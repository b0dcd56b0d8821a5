// The simple navigation builder (Lee & Popovic 2010, Section 5.1): clip x desired-direction
// slot, the direction relative to the character's facing; no position. Each clip's turn is
// warped onto a whole number of slots. Features in docs/scenarios.md.

#include <algorithm>
#include <cmath>

#include "core/scenario/scenario_space.h"

namespace styleirl {

namespace {

class NavigationSpace final : public ScenarioSpace {
 public:
  NavigationSpace(const Environment& env, const ClipLibrary& lib, const std::vector<int>& clips)
      : lib_(lib), clips_(clips), slots_(env.grid.direction_slots) {
    std::vector<int> scenario_index(lib.num_clips(), -1);
    for (size_t k = 0; k < clips.size(); ++k) scenario_index[clips[k]] = static_cast<int>(k);
    successors_.resize(clips.size());
    double vmax = 0;
    for (size_t k = 0; k < clips.size(); ++k) {
      for (int s : lib.clip(clips[k]).successors) {
        if (scenario_index[s] >= 0) successors_[k].push_back(scenario_index[s]);
      }
      vmax = std::max(vmax, speed(static_cast<int>(k)));
    }
    info_ = {
        {"toward", -1, 1,
         "cos(theta_d - theta_v): travel toward the desired direction (0 if still)"},
        {"toward_2", -1, 1, "cos(2 (theta_d - theta_v)) (0 if still)"},
        {"facing", -1, 1, "cos(theta_r): facing relative to the desired direction"},
        {"facing_2", -1, 1, "cos(2 theta_r)"},
        {"head", -1, 1, "cos(theta_h): head heading relative to the desired direction"},
        {"head_2", -1, 1, "cos(2 theta_h)"},
        {"speed", 0, vmax, "|v|, metres per second"},
        {"speed_2", 0, vmax * vmax, "|v|^2"},
        {"speed_3", 0, vmax * vmax * vmax, "|v|^3"},
        {"speed_4", 0, vmax * vmax * vmax * vmax, "|v|^4"},
    };
  }

  int slots() const { return slots_; }

  int64_t make_landings(const WarpBounds& bounds) {
    const double slot = 2 * M_PI / slots_;
    turn_slots_.assign(clips_.size(), 0);
    has_landing_.assign(clips_.size(), 0);
    int64_t dropped = 0;
    for (size_t k = 0; k < clips_.size(); ++k) {
      const Displacement own = lib_.clip(clips_[k]).own;
      Displacement target = own;
      const double turns = std::round(own.dtheta / slot);
      target.dtheta = turns * slot;
      landings_.push_back({static_cast<int>(k), target});
      if (!make_warp(own, target, 0, bounds)) {
        ++dropped;
        continue;
      }
      turn_slots_[k] = static_cast<int>(turns);
      has_landing_[k] = 1;
    }
    return dropped;
  }

  uint64_t bound() const override { return clips_.size() * static_cast<uint64_t>(slots_); }

  void expand(uint64_t key, std::vector<SpaceEdge>& out, DropCounts& dropped) const override {
    const int c = static_cast<int>(key / slots_), d = static_cast<int>(key % slots_);
    for (int next : successors_[c]) {
      if (!has_landing_[next]) {
        ++dropped.warp;
        continue;
      }
      const int nd = ((d - turn_slots_[next]) % slots_ + slots_) % slots_;
      out.push_back({static_cast<uint64_t>(next) * slots_ + nd, static_cast<uint32_t>(next), 0});
    }
  }

  void features(uint64_t key, const SpaceEdge& edge, std::span<float> phi) const override {
    const double desired = static_cast<double>(key % slots_) * 2 * M_PI / slots_;
    const ActionLanding& l = landings_[edge.landing];
    const LibraryClipInfo& clip = lib_.clip(clips_[l.clip]);
    const double v = speed(l.clip);
    const bool moving = !clip.tags.stand && std::hypot(l.target.dx, l.target.dz) > 1e-6;
    const double travel = std::atan2(l.target.dx, l.target.dz);  // left of forward is positive
    const double facing = l.target.dtheta / 2 - desired;         // mid-clip facing vs desired
    const double head = facing + clip.head_yaw_rad;
    phi[0] = moving ? static_cast<float>(std::cos(desired - travel)) : 0.0f;
    phi[1] = moving ? static_cast<float>(std::cos(2 * (desired - travel))) : 0.0f;
    phi[2] = static_cast<float>(std::cos(facing));
    phi[3] = static_cast<float>(std::cos(2 * facing));
    phi[4] = static_cast<float>(std::cos(head));
    phi[5] = static_cast<float>(std::cos(2 * head));
    phi[6] = static_cast<float>(v);
    phi[7] = static_cast<float>(v * v);
    phi[8] = static_cast<float>(v * v * v);
    phi[9] = static_cast<float>(v * v * v * v);
  }

  const std::vector<FeatureInfo>& feature_info() const override { return info_; }
  const std::vector<ActionLanding>& landings() const override { return landings_; }

 private:
  double speed(int k) const {
    const LibraryClipInfo& clip = lib_.clip(clips_[k]);
    return clip.tags.seconds > 0 ? std::hypot(clip.own.dx, clip.own.dz) / clip.tags.seconds : 0;
  }

  const ClipLibrary& lib_;
  std::vector<int> clips_;
  int slots_ = 60;
  std::vector<std::vector<int>> successors_;
  std::vector<int> turn_slots_;
  std::vector<char> has_landing_;
  std::vector<ActionLanding> landings_;  // one per clip, index = scenario clip
  std::vector<FeatureInfo> info_;
};

}  // namespace

Result<SpaceSetup> make_navigation_space(const Environment& env, const ClipLibrary& library,
                                         const std::vector<int>& clips,
                                         const std::vector<int>& start_clips,
                                         const WarpBounds& bounds) {
  auto space = std::make_unique<NavigationSpace>(env, library, clips);
  SpaceSetup setup;
  setup.landings_dropped = space->make_landings(bounds);
  const int d = space->slots();
  for (size_t i = 0; i < env.starts.size(); ++i) {
    const long slot = std::lround(env.starts[i].direction_deg / 360.0 * d);
    setup.starts.push_back(static_cast<uint64_t>(start_clips[i]) * d +
                           static_cast<uint64_t>(((slot % d) + d) % d));
  }
  setup.slots = d;
  setup.space = std::move(space);
  return setup;
}

}  // namespace styleirl
