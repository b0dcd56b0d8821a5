find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One Catch2 main shared by every test executable.
add_library(styleirl_catch_main STATIC catch_main.cpp)
target_link_libraries(styleirl_catch_main PUBLIC Catch2::Catch2)

# styleirl_core_tests: everything under tests/core, labelled "core" (the sanitizer preset runs these).
add_executable(styleirl_core_tests
  core/mdp/mdp_builder_test.cpp
  core/mdp/mdp_json_test.cpp
  core/mdp/mdp_json_fast_test.cpp
  core/mdp/mdp_binary_test.cpp
  core/mdp/demonstrations_json_test.cpp
  core/mdp/loader_corruption_test.cpp
  core/mdp/feature_subset_test.cpp
  core/solve/optimal_policy_test.cpp
  core/solve/tie_rule_test.cpp
  core/solve/cancel_test.cpp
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
add_executable(styleirl_cli_tests cli/cli_test.cpp cli/convert_test.cpp)
target_link_libraries(styleirl_cli_tests PRIVATE styleirl_cli styleirl_catch_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(styleirl_cli_tests PRIVATE STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
styleirl_warnings(styleirl_cli_tests)
catch_discover_tests(styleirl_cli_tests TEST_PREFIX "cli: " PROPERTIES LABELS cli)

# The installed binary itself: exit codes and the one-line error, as a user sees them.
add_test(NAME "cli: binary runs the demo" COMMAND styleirl demo)
set_tests_properties("cli: binary runs the demo" PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "mu_E \\(examples\\)")
add_test(NAME "cli: --version prints the project's version" COMMAND styleirl --version)
set_tests_properties("cli: --version prints the project's version" PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "^styleirl ${PROJECT_VERSION}\n$")
# cmake --install into a scratch prefix: the installed styleirl runs the demo on the assets
# installed beside it, and the licence and docs are there.
add_test(NAME "cli: cmake --install gives a working styleirl with its assets and docs"
         COMMAND sh -c "rm -rf \"$1\" && ${CMAKE_COMMAND} --install \"$0\" --prefix \"$1\" >/dev/null && \"$1/bin/styleirl\" demo && test -f \"$1/share/styleirl/assets/examples/gridworld.map\" && test -f \"$1/share/doc/StyleIRL/LICENSE\" && test -f \"$1/share/doc/StyleIRL/formats.md\" && echo installed-ok"
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_test)
set_tests_properties("cli: cmake --install gives a working styleirl with its assets and docs"
                     PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "installed-ok")
add_test(NAME "cli: binary fails with one line on a missing file"
         COMMAND sh -c "$0 solve --mdp /nonexistent.json --weights 1 2>&1; echo exit=$?"
                 $<TARGET_FILE:styleirl>)
set_tests_properties("cli: binary fails with one line on a missing file" PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "^styleirl solve: [^\n]*/nonexistent.json[^\n]*\nexit=1\n$")

# Output that cannot be written is a failure, for the binary as for the library.
add_test(NAME "cli: binary fails when standard output cannot be written"
         COMMAND sh -c "$0 solve --mdp $1 --weights 0,0,1 2>&1 >/dev/full; echo exit=$?; $0 motion info $2 2>&1 >&-; echo exit=$?"
                 $<TARGET_FILE:styleirl> ${PROJECT_SOURCE_DIR}/assets/examples/gridworld.mdp.json
                 ${PROJECT_SOURCE_DIR}/assets/motions/walk.bvh)
set_tests_properties("cli: binary fails when standard output cannot be written" PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "^styleirl solve: writing the output failed: No space left on device\nexit=1\nstyleirl motion info: writing the output failed: Bad file descriptor\nexit=1\n$")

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
  core/motion/io/hostile_input_test.cpp
  core/motion/io/normalize_test.cpp
  core/motion/io/real_data_test.cpp
  core/motion/base/root_motion_test.cpp
  core/motion/graph/segmentation_test.cpp
  core/motion/graph/motion_graph_test.cpp
  core/motion/io/corruption_test.cpp
  core/motion/generator/starter_library_test.cpp
  core/motion/playback/clip_warp_test.cpp
  core/motion/base/two_bone_ik_test.cpp
  core/motion/playback/transition_test.cpp
  core/motion/playback/foot_cleanup_test.cpp
  core/motion/playback/clip_path_test.cpp
  core/motion/base/mirror_test.cpp
  core/motion/io/take_file_test.cpp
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
add_executable(styleirl_motion_cli_tests cli/motion_cli_test.cpp cli/isolated_import_test.cpp)
target_link_libraries(styleirl_motion_cli_tests PRIVATE styleirl_cli styleirl_catch_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(styleirl_motion_cli_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STYLEIRL_MOCAP_DIR="${PROJECT_SOURCE_DIR}/../shared/data/mocap")
styleirl_warnings(styleirl_motion_cli_tests)
catch_discover_tests(styleirl_motion_cli_tests TEST_PREFIX "cli: " PROPERTIES LABELS cli
                     SKIP_REGULAR_EXPRESSION "SKIPPED: the real motion-capture data")
# The studio's import in a helper process (app/import_helper), through the styleirl binary.
add_executable(styleirl_import_helper_tests cli/import_helper_test.cpp)
target_link_libraries(styleirl_import_helper_tests PRIVATE styleirl_import_helper styleirl_core
                      styleirl_catch_main)
target_compile_definitions(styleirl_import_helper_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STYLEIRL_CLI_PATH="$<TARGET_FILE:styleirl>")
add_dependencies(styleirl_import_helper_tests styleirl)
styleirl_warnings(styleirl_import_helper_tests)
catch_discover_tests(styleirl_import_helper_tests TEST_PREFIX "cli: " PROPERTIES LABELS cli)
# End of motion.

# Scenarios: styleirl_scenario_tests, everything under tests/core/scenario, labelled "core".
add_executable(styleirl_scenario_tests
  core/scenario/conformance_test.cpp
  core/scenario/environment_json_test.cpp
  core/scenario/map_builder_test.cpp
  core/scenario/examples_test.cpp
  core/scenario/controllers_test.cpp
  core/scenario/steering_test.cpp
  core/scenario/hazard_test.cpp
  core/scenario/hazard_environment_test.cpp
  core/scenario/warm_cold_test.cpp
)
target_link_libraries(styleirl_scenario_tests PRIVATE styleirl_core styleirl_catch_main)
target_compile_definitions(styleirl_scenario_tests PRIVATE STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
styleirl_warnings(styleirl_scenario_tests)
catch_discover_tests(styleirl_scenario_tests TEST_PREFIX "core: " PROPERTIES LABELS core)
# The `scenario` commands, run in-process.
add_executable(styleirl_scenario_cli_tests cli/scenario_cli_test.cpp)
target_link_libraries(styleirl_scenario_cli_tests PRIVATE styleirl_cli styleirl_catch_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(styleirl_scenario_cli_tests PRIVATE STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
styleirl_warnings(styleirl_scenario_cli_tests)
catch_discover_tests(styleirl_scenario_cli_tests TEST_PREFIX "cli: " PROPERTIES LABELS cli)
# End of scenarios.

# Projects and exports: the `project`, `export`, `controller` and `bench blend` commands on
# projects the tests write, run in-process.
add_executable(styleirl_project_cli_tests cli/project_cli_test.cpp cli/export_cli_test.cpp)
target_link_libraries(styleirl_project_cli_tests PRIVATE styleirl_cli styleirl_catch_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(styleirl_project_cli_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
styleirl_warnings(styleirl_project_cli_tests)
catch_discover_tests(styleirl_project_cli_tests TEST_PREFIX "cli: " PROPERTIES LABELS cli)
# End of projects and exports.

# Formatting: every C++ source under app/, core/, render/ and tests/ matches .clang-format.
find_program(STYLEIRL_CLANG_FORMAT NAMES clang-format clang-format-14)
add_test(NAME "style: sources match .clang-format"
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/style/format_check.sh" "${PROJECT_SOURCE_DIR}"
                 "${STYLEIRL_CLANG_FORMAT}")
set_tests_properties("style: sources match .clang-format" PROPERTIES LABELS style
                     PASS_REGULAR_EXPRESSION "^format check: [0-9]+ files match")

# clang-tidy on the sources listed in tests/style/tidy_files.txt.
find_program(STYLEIRL_CLANG_TIDY NAMES clang-tidy clang-tidy-14)
add_test(NAME "style: clang-tidy finds nothing in the listed sources"
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/style/tidy_check.sh" "${PROJECT_SOURCE_DIR}"
                 "${PROJECT_BINARY_DIR}" "${STYLEIRL_CLANG_TIDY}")
set_tests_properties("style: clang-tidy finds nothing in the listed sources" PROPERTIES
                     LABELS style PASS_REGULAR_EXPRESSION "^tidy check: [0-9]+ files clean")

# Layers: no core module includes a module its target does not link; core/ has no Qt or GL.
add_test(NAME "style: includes keep the layers"
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/style/layering_check.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties("style: includes keep the layers" PROPERTIES LABELS style
                     PASS_REGULAR_EXPRESSION "^layering check: [0-9]+ files keep their layers")

if(STYLEIRL_STUDIO)
# render/: the Scene builder, the camera and CPU picking, with no display (labelled render).
add_executable(styleirl_render_tests render/scene_builder_test.cpp render/picking_test.cpp
  render/hazards_test.cpp)
target_link_libraries(styleirl_render_tests PRIVATE styleirl_render_scene styleirl_catch_main)
styleirl_warnings(styleirl_render_tests)
catch_discover_tests(styleirl_render_tests TEST_PREFIX "render: " PROPERTIES LABELS render)

# The studio (labelled studio). Its plain parts need no display; the window's tests run under
# Xvfb (24-bit, 1600x1000; Qt's offscreen platform has no OpenGL), one at a time so that no two
# xvfb-run pick the same display.
add_executable(styleirl_studio_tests studio/project_file_test.cpp studio/playback_test.cpp
  studio/recording_test.cpp studio/scenario_preview_test.cpp studio/learn_settings_test.cpp
  studio/environment_edits_test.cpp
  studio/compare_controller_test.cpp
  studio/mdp_cache_test.cpp studio/hazard_overlays_test.cpp)
target_link_libraries(styleirl_studio_tests PRIVATE styleirl_studio_lib styleirl_catch_main)
target_compile_definitions(styleirl_studio_tests PRIVATE STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
styleirl_warnings(styleirl_studio_tests)
catch_discover_tests(styleirl_studio_tests TEST_PREFIX "studio: " PROPERTIES LABELS studio)

# The studio's input sources and recording journal (app/studio/input): the gamepad through SDL's
# virtual joystick, the keyboard, input scripts, and a journal writer killed with SIGKILL. No
# display needed.
add_executable(styleirl_journal_writer_helper studio/input/journal_writer_helper.cpp)
target_link_libraries(styleirl_journal_writer_helper PRIVATE styleirl_studio_input)
styleirl_warnings(styleirl_journal_writer_helper)
add_executable(styleirl_studio_input_tests
  studio/input/gamepad_source_test.cpp
  studio/input/input_mixer_test.cpp
  studio/input/input_poller_test.cpp
  studio/input/keyboard_source_test.cpp
  studio/input/recording_journal_test.cpp
  studio/input/script_source_test.cpp
)
find_package(SDL2 REQUIRED)
target_link_libraries(styleirl_studio_input_tests PRIVATE styleirl_studio_input SDL2::SDL2
                      styleirl_catch_main)
target_compile_definitions(styleirl_studio_input_tests PRIVATE
  STYLEIRL_JOURNAL_HELPER="$<TARGET_FILE:styleirl_journal_writer_helper>")
add_dependencies(styleirl_studio_input_tests styleirl_journal_writer_helper)
styleirl_warnings(styleirl_studio_input_tests)
catch_discover_tests(styleirl_studio_input_tests TEST_PREFIX "studio: " PROPERTIES LABELS studio)

find_program(STYLEIRL_XVFB_RUN xvfb-run REQUIRED)
set(STYLEIRL_XVFB ${STYLEIRL_XVFB_RUN} -a -s "-screen 0 1600x1000x24")
# studio_gui_tests(NAME SOURCE CASES...): a Qt Test executable, one ctest entry per case.
function(studio_gui_tests name source)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE styleirl_studio_lib Qt6::Test)
  styleirl_warnings(${name})
  foreach(case ${ARGN})
    add_test(NAME "studio: window: ${case}" COMMAND ${STYLEIRL_XVFB} $<TARGET_FILE:${name}> ${case})
    set_tests_properties("studio: window: ${case}" PROPERTIES LABELS studio RESOURCE_LOCK xvfb
                         FAIL_REGULAR_EXPRESSION "FAIL!|Totals: [0-9]+ passed, [1-9]")
  endforeach()
endfunction()
studio_gui_tests(styleirl_studio_window_tests studio/studio_window_test.cpp
  opensDemoProject viewportDrawsTheCharacter playAndStepChangeThePose
  clipBrowserPlaysTheSelectedClip settingsEditsAreUndoable aboutNamesEveryLicence
  standardShortcuts layoutIsKeptAndResets)
studio_gui_tests(styleirl_studio_project_tests studio/studio_project_test.cpp
  saveAndReopenLoseNothing corruptFileGivesAMessageAndLosesNothing aMissingMotionLibraryIsNamed
  aLockedProjectIsRefused unsavedChangesAreAskedAbout)
studio_gui_tests(styleirl_studio_preview_tests studio/studio_preview_test.cpp
  previewSolvesOnTheWorkerThread anotherStyleAndStartSupersede anyEnvironmentOfTheScenario
  aStyleThatDoesNotFitGivesOneMessage blendSliderChangesThePolicy
  anExampleThatNoLongerReplaysIsFlagged)
studio_gui_tests(styleirl_studio_environment_tests studio/studio_environment_test.cpp
  dragAnObstacleUndoRedo deleteKeyRemovesTheSelectedItem resizeAndRaiseInTheInspector
  newEnvironmentOfEachKind placingAnObstacleOnAnExamplesPathFlagsIt saveAndReopenKeepsTheEdit)
studio_gui_tests(styleirl_studio_learn_tests studio/learn_worker_test.cpp
  learnsOnTheWorkerThread missingExamplesOrFeaturesAreExplained learnsFromASubsetOfFeatures
  cancelKeepsTheBestSoFar buildsTheProjectsEntriesOnTheWorker warmRelearnNeedsFewerSolves)
target_compile_definitions(styleirl_studio_learn_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
studio_gui_tests(styleirl_studio_learning_dock_tests studio/learning_dock_test.cpp
  featuresAreListedWithFormulasAndChoicesUndo learnAddsAStyleThatUndoRemoves
  compareDrawsOneCurvePerAlgorithm dockExplainsMissingExamplesOrFeatures
  plotDrawsEveryCurveInItsColour)
target_compile_definitions(styleirl_studio_learning_dock_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
studio_gui_tests(styleirl_studio_export_tests studio/export_menu_test.cpp
  exportsAControllerOffTheUiThread exportsWeights aBadRequestIsNamed)
target_link_libraries(styleirl_studio_export_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(styleirl_studio_export_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Compare (issue 17) and the before/after of a refinement (issue 18).
studio_gui_tests(styleirl_studio_compare_tests studio/compare_test.cpp
  bothStylesPlayInStepOnWorkers theSameStyleAgreesAndSwapAndStartReSolve
  bFollowsTheEnvironmentToAnotherScenario beforeAndAfterARefinement)
target_compile_definitions(styleirl_studio_compare_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Trimming and splitting examples in the Examples dock (issue 18).
studio_gui_tests(styleirl_studio_example_edit_tests studio/example_edit_test.cpp
  trimAndSplitThroughTheDock anExampleOfAnotherEnvironmentWaitsForItsMdp)
target_compile_definitions(styleirl_studio_example_edit_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Motion import through the helper process (issue 14): a real file, a crash, a hang, a bad file.
studio_gui_tests(styleirl_studio_import_tests studio/studio_import_test.cpp
  realMotionComesThroughTheHelper aCrashingImporterGivesOneMessage aHangingImporterIsStopped
  aBadFileIsNamed aMissingImporterIsNamed)
target_compile_definitions(styleirl_studio_import_tests PRIVATE
  STYLEIRL_MOCAP_DIR="${PROJECT_SOURCE_DIR}/../shared/data/mocap"
  STYLEIRL_CLI_PATH="$<TARGET_FILE:styleirl>")
add_dependencies(styleirl_studio_import_tests styleirl)
set_tests_properties("studio: window: realMotionComesThroughTheHelper" PROPERTIES
                     SKIP_REGULAR_EXPRESSION "SKIPPED: the real motion-capture data")

# Drive mode and recording (issue 18): keyboard, virtual gamepad, input script, unplug, and a
# child studio killed mid-recording and recovered.
studio_gui_tests(styleirl_studio_drive_tests studio/drive_test.cpp
  keyboardRecordingFollowsTheRuleAndReplays navigationStickSetsTheDesiredDirection
  gamepadRecordingPausesWhenUnplugged scriptRecordingFollowsTheRule killedRecordingIsRecovered
  takeOverFromThePausedPreview takeOverFromThePlayingPreview driveBindingsAreInTheShortcutSheet)
target_link_libraries(styleirl_studio_drive_tests PRIVATE SDL2::SDL2)
target_compile_definitions(styleirl_studio_drive_tests PRIVATE
  STYLEIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STYLEIRL_STUDIO_BIN="$<TARGET_FILE:styleirl-studio>")
add_dependencies(styleirl_studio_drive_tests styleirl-studio)
# The binary: --screenshot writes a picture and exits 0; a bad option exits 2 naming it.
add_test(NAME "studio: binary takes a screenshot"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/studio/screenshot_check.sh ${STYLEIRL_XVFB_RUN}
                 $<TARGET_FILE:styleirl-studio> ${CMAKE_CURRENT_BINARY_DIR}/studio_screenshot.png)
set_tests_properties("studio: binary takes a screenshot" PROPERTIES LABELS studio
                     RESOURCE_LOCK xvfb PASS_REGULAR_EXPRESSION "written"
                     ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/studio_config")
add_test(NAME "studio: binary refuses an unknown environment"
         COMMAND sh -c "$0 -a -s '-screen 0 1600x1000x24' $1 --environment Nowhere --screenshot x.png 2>&1; echo exit=$?"
                 ${STYLEIRL_XVFB_RUN} $<TARGET_FILE:styleirl-studio>)
set_tests_properties("studio: binary refuses an unknown environment" PROPERTIES LABELS studio
                     RESOURCE_LOCK xvfb
                     ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/studio_config"
                     PASS_REGULAR_EXPRESSION "no environment called \"Nowhere\" \\(it has: map_crates, map_pillars_8m, map_hurdles_10m, bombardment_corridor, navigation, bombardment_ahead, floor_spiral, map_corridor_11m, map_garden_9m, map_maze_12m, map_open_6m, map_scatter_12m, map_wall_gap_10m\\)\nexit=2\n$")
add_test(NAME "studio: binary refuses an unknown preview style"
         COMMAND sh -c "$0 -a -s '-screen 0 1600x1000x24' $1 --preview-style moonwalk --screenshot x.png 2>&1; echo exit=$?"
                 ${STYLEIRL_XVFB_RUN} $<TARGET_FILE:styleirl-studio>)
set_tests_properties("studio: binary refuses an unknown preview style" PROPERTIES LABELS studio
                     RESOURCE_LOCK xvfb
                     ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/studio_config"
                     PASS_REGULAR_EXPRESSION "no style called \"moonwalk\" \\(it has: normal, playful, watchful, procrastinating, relaxed, scared, backward, run, walk\\)\nexit=2\n$")
add_test(NAME "studio: binary refuses an unknown compare style"
         COMMAND sh -c "$0 -a -s '-screen 0 1600x1000x24' $1 --compare-style moonwalk --screenshot x.png 2>&1; echo exit=$?"
                 ${STYLEIRL_XVFB_RUN} $<TARGET_FILE:styleirl-studio>)
set_tests_properties("studio: binary refuses an unknown compare style" PROPERTIES LABELS studio
                     RESOURCE_LOCK xvfb
                     ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/studio_config"
                     PASS_REGULAR_EXPRESSION "no style called \"moonwalk\" \\(it has: normal, playful, watchful, procrastinating, relaxed, scared, backward, run, walk\\)\nexit=2\n$")
add_test(NAME "studio: binary names a corrupt project and exits 1"
         COMMAND sh -c "printf '{\"format\": ' > $2 && $0 -a -s '-screen 0 1600x1000x24' $1 $2 --screenshot x.png 2>&1; echo exit=$?"
                 ${STYLEIRL_XVFB_RUN} $<TARGET_FILE:styleirl-studio>
                 ${CMAKE_CURRENT_BINARY_DIR}/studio_corrupt.styleirl)
set_tests_properties("studio: binary names a corrupt project and exits 1" PROPERTIES
                     LABELS studio RESOURCE_LOCK xvfb
                     ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/studio_config"
                     PASS_REGULAR_EXPRESSION "studio_corrupt.styleirl: not valid JSON at byte [0-9]+[^\n]*\nexit=1\n$")
add_test(NAME "studio: binary refuses an unknown option"
         COMMAND sh -c "$0 --preview-styl x 2>&1; echo exit=$?" $<TARGET_FILE:styleirl-studio>)
set_tests_properties("studio: binary refuses an unknown option" PROPERTIES LABELS studio
                     PASS_REGULAR_EXPRESSION "^styleirl-studio: unknown option --preview-styl[^\n]*\n[^\n]*\nexit=2\n$")
endif()
