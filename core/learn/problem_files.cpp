#include "core/learn/problem_files.h"

#include "core/mdp/demonstrations_json.h"
#include "core/mdp/mdp_binary.h"

namespace styleirl {

Result<ProblemFiles> load_problem_files(
    const std::vector<std::pair<std::string, std::string>>& mdp_and_demos) {
  if (mdp_and_demos.empty()) return Error{"no examples: give at least one MDP and demonstrations"};
  ProblemFiles files;
  for (const auto& [mdp_path, demos_path] : mdp_and_demos) {
    Result<Mdp> mdp = load_mdp(mdp_path);
    if (!mdp) return Error{mdp.error()};
    Result<Demonstrations> demos = load_demonstrations_json(demos_path);
    if (!demos) return Error{demos.error()};
    if (Status s = validate_demonstrations(*demos, *mdp, demos_path); !s) return Error{s.error()};
    files.mdps.push_back(std::make_unique<Mdp>(std::move(*mdp)));
    std::vector<Example> ex = make_examples(*files.mdps.back(), *demos, demos_path);
    files.examples.insert(files.examples.end(), std::make_move_iterator(ex.begin()),
                          std::make_move_iterator(ex.end()));
    files.paths.emplace_back(mdp_path, demos_path);
  }
  return files;
}

}  // namespace styleirl
