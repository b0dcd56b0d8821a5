# styleirl_cli: the command-line tool's logic, a library so the tests can run its commands.
add_library(styleirl_cli STATIC
  cli.cpp
  options.cpp
  output_checks.cpp
  json_output.cpp
  grid_world_example.cpp
  solve_command.cpp
  solve_options.cpp
  blend_command.cpp
  mu_command.cpp
  convert_command.cpp
  bench_load_command.cpp
  bench_solve_command.cpp
  random_mdp_options.cpp
  demo_command.cpp
  example_command.cpp
)
target_link_libraries(styleirl_cli PUBLIC styleirl_core styleirl_project)
target_compile_definitions(styleirl_cli PRIVATE STYLEIRL_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
                           STYLEIRL_VERSION="${PROJECT_VERSION}")
styleirl_warnings(styleirl_cli)

add_executable(styleirl main.cpp)
target_link_libraries(styleirl PRIVATE styleirl_cli)
styleirl_warnings(styleirl)

# Motion: the `motion` commands.
target_sources(styleirl_cli PRIVATE
  motion_options.cpp
  motion_command.cpp
  motion_graph_command.cpp
  motion_starter_command.cpp
  motion_bench_command.cpp
  motion_play_command.cpp
  motion_import_command.cpp
  isolated_import.cpp
)
# End of motion.

# Learners: the `learn`, `compare` and `bench learn` commands.
target_sources(styleirl_cli PRIVATE
  learn_inputs.cpp
  learn_command.cpp
  compare_command.cpp
  bench_learn_command.cpp
  bench_grid_command.cpp
)
# End of learners.

# Scenarios: the `scenario` commands.
target_sources(styleirl_cli PRIVATE
  scenario_options.cpp
  scenario_command.cpp
  scenario_play_command.cpp
  scenario_learn_inputs.cpp
  scenario_examples_command.cpp
  scenario_evaluate_command.cpp
)
target_link_libraries(styleirl_cli PRIVATE nlohmann_json::nlohmann_json)
# End of scenarios.

# Projects and exports: the `project`, `export`, `controller` and `bench blend` commands.
target_sources(styleirl_cli PRIVATE
  project_command.cpp
  export_command.cpp
  controller_command.cpp
  bench_blend_command.cpp
)
# End of projects and exports.
