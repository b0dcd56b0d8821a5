#include "app/cli/grid_world_example.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/solve/optimal_policy.h"
#include "core/solve/rollout.h"

namespace styleirl::cli {

std::string default_assets_dir() {
  if (const char* env = std::getenv("STYLEIRL_ASSETS"); env && *env) return env;
  // An installed binary (cmake --install) finds its assets beside it: PREFIX/share/styleirl.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path() / "share" / "styleirl" / "assets";
    if (std::filesystem::is_directory(installed, ec)) return installed.string();
  }
  return STYLEIRL_ASSETS_DIR;
}

Result<GridWorldExample> make_grid_world_example(const std::string& assets_dir) {
  const std::string map_path = assets_dir + "/examples/gridworld.map";
  Result<std::vector<std::string>> rows = read_grid_map(map_path);
  if (!rows) return Error{rows.error()};
  Result<GridWorld> world = make_grid_world(*rows, kExampleGamma);
  if (!world) return Error{map_path + ": " + world.error()};
  Result<Solution> expert = solve(world->mdp, kExampleWeights);
  if (!expert) return Error{expert.error()};
  Demonstrations demos;
  for (StateId s : world->mdp.start_states()) {
    demos.trajectories.push_back(record_policy(world->mdp, expert->policy, s, kExampleSteps));
  }
  return GridWorldExample{std::move(world).value(), std::move(demos)};
}

}  // namespace styleirl::cli
