# styleirl_cli: the command-line tool's logic, a library so the tests can run its commands.
add_library(styleirl_cli STATIC
  cli.cpp
  options.cpp
  json_output.cpp
  grid_world_example.cpp
  solve_command.cpp
  blend_command.cpp
  mu_command.cpp
  bench_solve_command.cpp
  random_mdp_options.cpp
  demo_command.cpp
  example_command.cpp
)
target_link_libraries(styleirl_cli PUBLIC styleirl_core)
target_compile_definitions(styleirl_cli PRIVATE STYLEIRL_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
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
  motion_gait_command.cpp
  stick_figure_png.cpp
)
# End of motion.

# Learners: the `learn`, `compare` and `bench learn` commands.
target_sources(styleirl_cli PRIVATE
  learn_inputs.cpp
  learn_command.cpp
  compare_command.cpp
  bench_learn_command.cpp
)
# End of learners.
