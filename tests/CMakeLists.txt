find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One Catch2 main shared by every test executable.
add_library(styleirl_catch_main STATIC catch_main.cpp)
target_link_libraries(styleirl_catch_main PUBLIC Catch2::Catch2)

# styleirl_core_tests: everything under tests/core, labelled "core" (the sanitizer preset runs these).
add_executable(styleirl_core_tests
  core/mdp/mdp_builder_test.cpp
  core/mdp/mdp_json_test.cpp
  core/mdp/demonstrations_json_test.cpp
  core/mdp/loader_corruption_test.cpp
  core/solve/optimal_policy_test.cpp
  core/solve/policy_evaluation_test.cpp
  core/solve/rewards_test.cpp
  core/solve/feature_expectations_test.cpp
  core/util/parallel_test.cpp
)
target_link_libraries(styleirl_core_tests PRIVATE styleirl_core styleirl_catch_main)
target_compile_definitions(styleirl_core_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
styleirl_warnings(styleirl_core_tests)
catch_discover_tests(styleirl_core_tests TEST_PREFIX "core: " PROPERTIES LABELS core)

# styleirl_learn_tests: the learners (tests/core/learn), labelled "core" like the rest of core.
add_executable(styleirl_learn_tests
  core/learn/min_norm_point_test.cpp
  core/learn/feature_hull_test.cpp
  core/learn/learning_problem_test.cpp
  core/learn/learner_test.cpp
  core/learn/convex_learner_test.cpp
  core/learn/refinement_test.cpp
  core/learn/blend_test.cpp
)
target_link_libraries(styleirl_learn_tests PRIVATE styleirl_core styleirl_catch_main)
target_compile_definitions(styleirl_learn_tests PRIVATE STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
styleirl_warnings(styleirl_learn_tests)
catch_discover_tests(styleirl_learn_tests TEST_PREFIX "core: " PROPERTIES LABELS core)
# The learner commands, run in-process (labelled cli like the other command tests).
add_executable(styleirl_learn_cli_tests cli/learn_commands_test.cpp)
target_link_libraries(styleirl_learn_cli_tests PRIVATE styleirl_cli styleirl_catch_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(styleirl_learn_cli_tests PRIVATE STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
styleirl_warnings(styleirl_learn_cli_tests)
catch_discover_tests(styleirl_learn_cli_tests TEST_PREFIX "cli: " PROPERTIES LABELS cli)

# styleirl_cli_tests: the command-line tool, run in-process.
add_executable(styleirl_cli_tests cli/cli_test.cpp)
target_link_libraries(styleirl_cli_tests PRIVATE styleirl_cli styleirl_catch_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(styleirl_cli_tests PRIVATE STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
styleirl_warnings(styleirl_cli_tests)
catch_discover_tests(styleirl_cli_tests TEST_PREFIX "cli: " PROPERTIES LABELS cli)

# The installed binary itself: exit codes and the one-line error, as a user sees them.
add_test(NAME "cli: binary runs the demo" COMMAND styleirl demo)
set_tests_properties("cli: binary runs the demo" PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "mu_E \\(examples\\)")
add_test(NAME "cli: binary fails with one line on a missing file"
         COMMAND sh -c "$0 solve --mdp /nonexistent.json --weights 1 2>&1; echo exit=$?"
                 $<TARGET_FILE:styleirl>)
set_tests_properties("cli: binary fails with one line on a missing file" PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "^styleirl solve: [^\n]*/nonexistent.json[^\n]*\nexit=1\n$")

# libFuzzer targets for the file readers (clang; see tests/fuzz/CMakeLists.txt).
if(STYLEIRL_FUZZ)
  add_subdirectory(fuzz)
endif()

# Motion: styleirl_motion_tests, everything under tests/core/motion, labelled "core" like the
# rest of core's tests. STYLEIRL_MOCAP_DIR is the real motion-capture data next to the checkout;
# the tests that need it say they are skipped when it is absent.
add_executable(styleirl_motion_tests
  core/motion/io/bvh_check_test.cpp
  core/motion/io/motion_import_test.cpp
  core/motion/io/normalize_test.cpp
  core/motion/io/real_data_test.cpp
  core/motion/base/root_motion_test.cpp
  core/motion/graph/segmentation_test.cpp
  core/motion/graph/motion_graph_test.cpp
  core/motion/io/corruption_test.cpp
  core/motion/generator/starter_library_test.cpp
  core/motion/generator/starter_gait_test.cpp
  core/motion/playback/clip_warp_test.cpp
  core/motion/base/two_bone_ik_test.cpp
  core/motion/playback/transition_test.cpp
  core/motion/playback/foot_cleanup_test.cpp
  core/motion/playback/clip_path_test.cpp
  core/motion/base/mirror_test.cpp
)
target_link_libraries(styleirl_motion_tests PRIVATE styleirl_core styleirl_catch_main assimp::assimp)
target_compile_definitions(styleirl_motion_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STYLEIRL_MOCAP_DIR="${PROJECT_SOURCE_DIR}/../shared/data/mocap")
styleirl_warnings(styleirl_motion_tests)
# A test that finds no data prints "SKIPPED: ..."; ctest then reports it as skipped, not passed.
catch_discover_tests(styleirl_motion_tests TEST_PREFIX "core: " PROPERTIES LABELS core
                     SKIP_REGULAR_EXPRESSION "SKIPPED: the real motion-capture data")
# The `motion` commands, run in-process.
add_executable(styleirl_motion_cli_tests cli/motion_cli_test.cpp)
target_link_libraries(styleirl_motion_cli_tests PRIVATE styleirl_cli styleirl_catch_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(styleirl_motion_cli_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STYLEIRL_MOCAP_DIR="${PROJECT_SOURCE_DIR}/../shared/data/mocap")
styleirl_warnings(styleirl_motion_cli_tests)
catch_discover_tests(styleirl_motion_cli_tests TEST_PREFIX "cli: " PROPERTIES LABELS cli
                     SKIP_REGULAR_EXPRESSION "SKIPPED: the real motion-capture data")
# End of motion.

# Formatting: every C++ source under app/, core/, render/ and tests/ matches .clang-format.
find_program(STYLEIRL_CLANG_FORMAT NAMES clang-format clang-format-14)
add_test(NAME "style: sources match .clang-format"
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/style/format_check.sh" "${PROJECT_SOURCE_DIR}"
                 "${STYLEIRL_CLANG_FORMAT}")
set_tests_properties("style: sources match .clang-format" PROPERTIES LABELS style
                     PASS_REGULAR_EXPRESSION "^format check: [0-9]+ files match")

# Layers: no core module includes a module its target does not link; core/ has no Qt or GL.
add_test(NAME "style: includes keep the layers"
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/style/layering_check.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties("style: includes keep the layers" PROPERTIES LABELS style
                     PASS_REGULAR_EXPRESSION "^layering check: [0-9]+ files keep their layers")
