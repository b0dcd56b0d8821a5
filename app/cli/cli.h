#pragma once
// The styleirl command-line tool: `styleirl COMMAND [options]`. Output goes to `out` (JSON for
// the data commands), problems to `err` as one line; the return value is the exit code
// (0 success, 1 failure, 2 usage error). Nothing here exits the process.

#include <ostream>
#include <string>
#include <vector>

#include "core/util/result.h"

namespace styleirl::cli {

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// The commands, each in its own file. args are what follows the command words.
Status run_solve(const std::vector<std::string>& args, std::ostream& out);
Status run_mu(const std::vector<std::string>& args, std::ostream& out);
Status run_bench_solve(const std::vector<std::string>& args, std::ostream& out);
Status run_demo(const std::vector<std::string>& args, std::ostream& out);
Status run_example(const std::vector<std::string>& args, std::ostream& out);
Status run_blend(const std::vector<std::string>& args, std::ostream& out);
Status run_bench_load(const std::vector<std::string>& args, std::ostream& out);
Status run_convert(const std::vector<std::string>& args, std::ostream& out);
Status run_motion_info(const std::vector<std::string>& args, std::ostream& out);
Status run_motion_graph(const std::vector<std::string>& args, std::ostream& out);
Status run_motion_starter(const std::vector<std::string>& args, std::ostream& out);
Status run_motion_bench(const std::vector<std::string>& args, std::ostream& out);
Status run_motion_play(const std::vector<std::string>& args, std::ostream& out);
Status run_motion_import(const std::vector<std::string>& args, std::ostream& out);
// Learners: learn_command.cpp, compare_command.cpp, bench_learn_command.cpp.
Status run_learn(const std::vector<std::string>& args, std::ostream& out);
Status run_compare(const std::vector<std::string>& args, std::ostream& out);
Status run_bench_learn(const std::vector<std::string>& args, std::ostream& out);
Status run_bench_grid(const std::vector<std::string>& args, std::ostream& out);

// Scenarios: scenario_command.cpp, scenario_play_command.cpp.
Status run_scenario_list(const std::vector<std::string>& args, std::ostream& out);
Status run_scenario_build(const std::vector<std::string>& args, std::ostream& out);
Status run_scenario_play(const std::vector<std::string>& args, std::ostream& out);
Status run_scenario_examples(const std::vector<std::string>& args, std::ostream& out);
Status run_scenario_evaluate(const std::vector<std::string>& args, std::ostream& out);

// Projects and exports: project_command.cpp, export_command.cpp, controller_command.cpp,
// bench_blend_command.cpp.
Status run_project_info(const std::vector<std::string>& args, std::ostream& out);
Status run_project_check(const std::vector<std::string>& args, std::ostream& out);
Status run_export_weights(const std::vector<std::string>& args, std::ostream& out);
Status run_export_controller(const std::vector<std::string>& args, std::ostream& out);
Status run_export_motion(const std::vector<std::string>& args, std::ostream& out);
Status run_controller_run(const std::vector<std::string>& args, std::ostream& out);
Status run_bench_blend(const std::vector<std::string>& args, std::ostream& out);

}  // namespace styleirl::cli
