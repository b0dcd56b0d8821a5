# styleirl_core: data, import, MDPs, solvers and learners. No Qt, no OpenGL.
add_library(styleirl_core STATIC
  util/parallel.cpp
  util/large_allocator.cpp
  util/memory_usage.cpp
  mdp/mdp.cpp
  mdp/random_mdp.cpp
  mdp/grid_world.cpp
  mdp/json_reading.cpp
  mdp/json_writing.cpp
  mdp/mdp_json.cpp
  mdp/demonstrations_json.cpp
  solve/rewards.cpp
  solve/policy_evaluation.cpp
  solve/incremental_evaluation.cpp
  solve/optimal_policy.cpp
  solve/lexicographic_ties.cpp
  solve/feature_expectations.cpp
  learn/min_norm_point.cpp
  learn/affine_frame.cpp
  learn/feature_hull.cpp
  learn/qhull_calls.cpp
  learn/facet_table.cpp
  learn/learning_problem.cpp
  learn/feature_oracle.cpp
  learn/learner.cpp
  learn/projection_learner.cpp
  learn/max_margin_learner.cpp
  learn/convex_learner.cpp
  learn/make_learner.cpp
  learn/blend.cpp
  learn/problem_files.cpp
)
target_include_directories(styleirl_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(styleirl_core PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json Threads::Threads Qhull::qhull_r)
styleirl_warnings(styleirl_core)

# Motion: skeletons, takes and clips, import (Assimp stays private to core), the motion graph.
target_sources(styleirl_core PRIVATE
  motion/skeleton.cpp
  motion/clip.cpp
  motion/bvh_check.cpp
  motion/motion_import.cpp
  motion/forward_kinematics.cpp
  motion/joint_roles.cpp
  motion/mirror.cpp
  motion/normalize.cpp
  motion/root_motion.cpp
  motion/foot_contacts.cpp
  motion/segmentation.cpp
  motion/take_analysis.cpp
  motion/clip_tags.cpp
  motion/motion_graph.cpp
  motion/motion_library.cpp
  motion/bvh_writer.cpp
  motion/procedural_gait.cpp
  motion/starter_library.cpp
  motion/clip_warp.cpp
  motion/two_bone_ik.cpp
  motion/transition.cpp
  motion/foot_cleanup.cpp
  motion/clip_path.cpp
)
target_link_libraries(styleirl_core PRIVATE assimp::assimp)
# End of motion.
