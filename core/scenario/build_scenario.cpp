#include "core/scenario/build_scenario.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "core/scenario/scenario_space.h"

namespace styleirl {

// Fills a ScenarioMdp's private parts (the builder is its only maker).
struct ScenarioMdpAccess {
  static std::shared_ptr<ScenarioMdp> make(Mdp mdp) {
    return std::shared_ptr<ScenarioMdp>(new ScenarioMdp(std::move(mdp)));
  }
  static void fill(ScenarioMdp& m, const Environment& env,
                   std::shared_ptr<const ClipLibrary> library, std::vector<int> clips,
                   const SpaceSetup& setup, ExploredMdp& explored) {
    m.env_ = env;
    m.library_ = std::move(library);
    m.clips_ = std::move(clips);
    m.features_ = setup.space->feature_info();
    m.landings_ = setup.space->landings();
    m.nx_ = setup.nx;
    m.nz_ = setup.nz;
    m.slots_ = setup.slots;
    m.phases_ = setup.phases;
    m.bomb_base_ = setup.bomb_base;
    m.keys_ = std::move(explored.keys);
    m.landing_ = std::move(explored.edge_landing);
  }
  static BuildReport& report(ScenarioMdp& m) { return m.report_; }
};

namespace {

bool has_tag(const ClipTags& t, const std::string& tag) {
  if (tag == "stand") return t.stand;
  if (tag == "walk") return t.walk;
  if (tag == "run") return t.run;
  if (tag == "jump") return t.jump;
  if (tag == "sidestep") return t.sidestep;
  if (tag == "backward") return t.backward;
  if (tag == "turn") return t.turn;
  return false;
}

Status check_selection(const ClipSelection& sel, const ClipLibrary& library) {
  const std::set<std::string> tags = {"stand",    "walk",     "run", "jump",
                                      "sidestep", "backward", "turn"};
  for (const auto* list : {&sel.tags, &sel.exclude_tags}) {
    for (const std::string& t : *list) {
      if (!tags.count(t)) {
        return Error{"clips: unknown tag \"" + t +
                     "\" (tags are stand, walk, run, jump, sidestep, backward, turn)"};
      }
    }
  }
  std::set<std::string> takes;
  for (int c = 0; c < library.num_clips(); ++c) takes.insert(library.clip(c).take);
  for (const std::string& t : sel.takes) {
    if (!takes.count(t)) return Error{"clips: no take \"" + t + "\" in the motion library"};
  }
  return {};
}

}  // namespace

Result<std::vector<int>> select_clips(const Environment& env, const ClipLibrary& library,
                                      int* selected) {
  const ClipSelection& sel = env.clips;
  if (Status s = check_selection(sel, library); !s) return Error{s.error()};
  std::vector<int> chosen;
  const std::set<std::string> takes(sel.takes.begin(), sel.takes.end());
  for (int c = 0; c < library.num_clips(); ++c) {
    const LibraryClipInfo& clip = library.clip(c);
    bool in = (sel.takes.empty() && sel.tags.empty()) || takes.count(clip.take);
    for (const std::string& t : sel.tags) in = in || has_tag(clip.tags, t);
    for (const std::string& t : sel.exclude_tags) in = in && !has_tag(clip.tags, t);
    if (in) chosen.push_back(c);
  }
  if (selected) *selected = static_cast<int>(chosen.size());
  if (chosen.empty()) return Error{"clips: the selection matches no clip of the motion library"};
  // The largest strongly connected component of the selection's subgraph.
  std::vector<int> index(library.num_clips(), -1);
  for (size_t k = 0; k < chosen.size(); ++k) index[chosen[k]] = static_cast<int>(k);
  std::vector<int64_t> offsets{0};
  std::vector<int32_t> targets;
  std::vector<char> self(chosen.size(), 0);
  for (size_t k = 0; k < chosen.size(); ++k) {
    for (int s : library.clip(chosen[k]).successors) {
      if (index[s] < 0) continue;
      targets.push_back(index[s]);
      if (index[s] == static_cast<int>(k)) self[k] = 1;
    }
    offsets.push_back(static_cast<int64_t>(targets.size()));
  }
  const std::vector<int32_t> comp = strongly_connected_components(offsets, targets);
  std::vector<int> size(chosen.size() + 1, 0);
  for (int32_t c : comp) ++size[c];
  int best = -1;
  for (size_t k = 0; k < chosen.size(); ++k) {
    const bool usable = size[comp[k]] > 1 || self[k];
    if (usable && (best < 0 || size[comp[k]] > size[best])) best = comp[k];
  }
  if (best < 0) {
    return Error{"clips: the " + std::to_string(chosen.size()) +
                 " selected clips have no usable component (no clip can follow another in a "
                 "cycle)"};
  }
  std::vector<int> out;
  for (size_t k = 0; k < chosen.size(); ++k) {
    if (comp[k] == best) out.push_back(chosen[k]);
  }
  return out;
}

namespace {

Result<std::vector<int>> start_clips(const Environment& env, const ClipLibrary& library,
                                     const std::vector<int>& clips) {
  int fallback = 0;
  for (size_t k = 0; k < clips.size(); ++k) {
    if (library.clip(clips[k]).tags.stand) {
      fallback = static_cast<int>(k);
      break;
    }
  }
  std::vector<int> out;
  for (size_t i = 0; i < env.starts.size(); ++i) {
    const std::string& name = env.starts[i].clip;
    if (name.empty()) {
      out.push_back(fallback);
      continue;
    }
    int found = -1;
    for (size_t k = 0; k < clips.size(); ++k) {
      if (library.clip(clips[k]).name == name) found = static_cast<int>(k);
    }
    if (found < 0) {
      return Error{"start " + std::to_string(i) + ": clip \"" + name +
                   "\" is not among the MDP's clips (" +
                   (library.find(name) ? "not selected, or outside the largest strongly "
                                         "connected component of the selection"
                                       : "no such clip in the motion library") +
                   ")"};
    }
    out.push_back(found);
  }
  return out;
}

Result<SpaceSetup> make_space(const Environment& env, const ClipLibrary& library,
                              const std::vector<int>& clips, const std::vector<int>& starts,
                              const WarpBounds& bounds) {
  switch (env.kind) {
    case ScenarioKind::kNavigation:
      return make_navigation_space(env, library, clips, starts, bounds);
    case ScenarioKind::kMap:
      return make_map_space(env, library, clips, starts, bounds);
    case ScenarioKind::kBombardment:
      return make_bombardment_space(env, library, clips, starts, bounds);
    case ScenarioKind::kFloor:
      return make_floor_space(env, library, clips, starts, bounds);
  }
  return Error{"unknown scenario kind"};
}

}  // namespace

Result<std::shared_ptr<const ScenarioMdp>> build_scenario(
    const Environment& env, std::shared_ptr<const ClipLibrary> library,
    const BuildOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (Status s = env.validate(); !s) return Error{env.name + ": " + s.error()};
  BuildReport report;
  Result<std::vector<int>> clips = select_clips(env, *library, &report.clips_selected);
  if (!clips) return Error{env.name + ": " + clips.error()};
  report.clips_used = static_cast<int>(clips->size());
  Result<std::vector<int>> starts = start_clips(env, *library, *clips);
  if (!starts) return Error{env.name + ": " + starts.error()};
  WarpBounds bounds = options.warp;
  if (options.widen_to_grid) {
    const bool grid = env.kind != ScenarioKind::kNavigation;
    const int slots = grid ? env.grid.heading_slots : env.grid.direction_slots;
    bounds.rotation_rad = std::max(bounds.rotation_rad, M_PI / slots + 1e-9);
    if (grid) {
      bounds.translation_m = std::max(bounds.translation_m, env.grid.cell_m * M_SQRT1_2 + 1e-9);
    }
  }
  Result<SpaceSetup> setup = make_space(env, *library, *clips, *starts, bounds);
  if (!setup) return Error{env.name + ": " + setup.error()};
  report.landings_dropped = setup->landings_dropped;
  report.states_bound = static_cast<int64_t>(setup->space->bound());
  Result<ExploredMdp> explored =
      explore_space(*setup->space, setup->starts, env.gamma, report, options.cancel);
  if (!explored) return Error{env.name + ": " + explored.error()};
  std::shared_ptr<ScenarioMdp> m = ScenarioMdpAccess::make(std::move(explored->mdp));
  ScenarioMdpAccess::fill(*m, env, std::move(library), std::move(*clips), *setup, *explored);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ScenarioMdpAccess::report(*m) = report;
  return std::shared_ptr<const ScenarioMdp>(std::move(m));
}

}  // namespace styleirl
