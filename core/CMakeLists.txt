# core: data, import, MDPs, solvers and learners. No Qt, no OpenGL.
#
# One static library per module, each linking only the modules below it:
#
#   util <- mdp <- solve <- learn
#   util <- motion_base <- motion_io <- motion_graph
#           motion_base <- motion_playback;  motion_io <- motion_generator
#   motion_graph, motion_playback, solve <- scenario <- export
#
# tests/style/layering_check.sh fails the test suite when a source includes a header of a module
# its target does not link. styleirl_core is the whole of core, for the programs and tests.

# styleirl_core_module(NAME SOURCES... [DEPS targets...] [PRIVATE_DEPS targets...])
function(styleirl_core_module name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS")
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  styleirl_warnings(${name})
  set_property(GLOBAL APPEND PROPERTY STYLEIRL_CORE_MODULES ${name})
endfunction()

styleirl_core_module(styleirl_util
  SOURCES util/parallel.cpp util/large_allocator.cpp util/memory_usage.cpp
  PRIVATE_DEPS Threads::Threads)

styleirl_core_module(styleirl_mdp
  SOURCES mdp/mdp.cpp mdp/random_mdp.cpp mdp/grid_world.cpp mdp/json_reading.cpp
          mdp/json_writing.cpp mdp/mdp_json.cpp mdp/mdp_binary.cpp mdp/demonstrations_json.cpp
          mdp/feature_subset.cpp mdp/mdp_json_fast.cpp
  DEPS styleirl_util
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

styleirl_core_module(styleirl_solve
  SOURCES solve/rewards.cpp solve/policy_evaluation.cpp solve/incremental_evaluation.cpp
          solve/optimal_policy.cpp solve/lexicographic_ties.cpp solve/feature_expectations.cpp
          solve/rollout.cpp
  DEPS styleirl_mdp Eigen3::Eigen)

styleirl_core_module(styleirl_learn
  SOURCES learn/min_norm_point.cpp learn/affine_frame.cpp learn/feature_hull.cpp
          learn/qhull_calls.cpp learn/facet_table.cpp learn/learning_problem.cpp
          learn/feature_oracle.cpp learn/learner.cpp learn/projection_learner.cpp
          learn/max_margin_learner.cpp learn/convex_learner.cpp learn/make_learner.cpp
          learn/blend.cpp learn/problem_files.cpp
  DEPS styleirl_solve Eigen3::Eigen
  PRIVATE_DEPS Qhull::qhull_r)

# Motion, split by role as ozz-animation splits its runtime from its offline tools:
# base (skeletons, clips, kinematics), io (file import and BVH export; Assimp stays private here),
# graph (analysis, segmentation, the motion graph and library), playback (warps, transitions,
# foot clean-up, clip paths), generator (the procedural starter library).
styleirl_core_module(styleirl_motion_base
  SOURCES motion/base/skeleton.cpp motion/base/clip.cpp motion/base/forward_kinematics.cpp
          motion/base/joint_roles.cpp motion/base/mirror.cpp motion/base/root_motion.cpp
          motion/base/foot_contacts.cpp motion/base/two_bone_ik.cpp
  DEPS styleirl_util Eigen3::Eigen)

styleirl_core_module(styleirl_motion_io
  SOURCES motion/io/bvh_check.cpp motion/io/format_check.cpp motion/io/gltf_check.cpp motion/io/gltf_references.cpp
          motion/io/fbx_check.cpp motion/io/motion_import.cpp motion/io/normalize.cpp
          motion/io/bvh_writer.cpp motion/io/gltf_writer.cpp
          motion/io/take_file.cpp
  DEPS styleirl_motion_base
  PRIVATE_DEPS assimp::assimp nlohmann_json::nlohmann_json)

styleirl_core_module(styleirl_motion_graph
  SOURCES motion/graph/segmentation.cpp motion/graph/take_analysis.cpp
          motion/graph/clip_tags.cpp motion/graph/motion_graph.cpp
          motion/graph/motion_library.cpp
  DEPS styleirl_motion_io)

styleirl_core_module(styleirl_motion_playback
  SOURCES motion/playback/transition.cpp motion/playback/clip_warp.cpp
          motion/playback/foot_cleanup.cpp motion/playback/clip_path.cpp
  DEPS styleirl_motion_base)

styleirl_core_module(styleirl_motion_generator
  SOURCES motion/generator/procedural_gait.cpp motion/generator/starter_library.cpp
  DEPS styleirl_motion_io)

add_library(styleirl_motion INTERFACE)
target_link_libraries(styleirl_motion INTERFACE styleirl_motion_base styleirl_motion_io
                      styleirl_motion_graph styleirl_motion_playback styleirl_motion_generator)

# Scenarios (Lee & Popovic 2010, Section 5): environments -> builders -> ScenarioMdp.
styleirl_core_module(styleirl_scenario
  SOURCES scenario/environment.cpp scenario/environment_json.cpp scenario/clip_library.cpp
          scenario/scenario_mdp.cpp scenario/build_scenario.cpp scenario/explore.cpp
          scenario/map_space.cpp scenario/navigation_space.cpp scenario/examples.cpp
          scenario/controllers.cpp scenario/text_file.cpp
          scenario/steering.cpp
          scenario/grid_moves.cpp scenario/bombardment_space.cpp scenario/floor_space.cpp
          scenario/statistics.cpp
  DEPS styleirl_solve styleirl_motion_graph styleirl_motion_playback
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# Exports a game or a tool takes without the learner: a style's weights, a controller.
styleirl_core_module(styleirl_export
  SOURCES export/style_weights.cpp export/controller_file.cpp export/controller_reader.cpp
  DEPS styleirl_scenario
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

add_library(styleirl_core INTERFACE)
target_link_libraries(styleirl_core INTERFACE styleirl_util styleirl_mdp styleirl_solve
                      styleirl_learn styleirl_motion styleirl_scenario styleirl_export)
