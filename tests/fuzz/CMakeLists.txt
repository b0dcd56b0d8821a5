# libFuzzer targets for the interchange-format readers and the BVH import, built when
# STYLEIRL_FUZZ is ON (clang only). Each is also a ctest test (label "core") that runs a bounded campaign starting from the
# committed seed corpus; new inputs it finds go to the build tree, never to the source tree, and
# a crashing input is saved in the build's tests/fuzz/ as <target>-crash-<hash>.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STYLEIRL_FUZZ needs clang for libFuzzer (configure with CXX=clang++)")
endif()

# libFuzzer steers by coverage, so the library under test needs the coverage instrumentation
# too, not only the fuzz targets (it does not change what the library does).
get_property(core_modules GLOBAL PROPERTY STYLEIRL_CORE_MODULES)
foreach(module IN LISTS core_modules)
  target_compile_options(${module} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

# styleirl_fuzz_target(name corpus [libraries...]): tests/fuzz/<name>.cpp, linked with the
# libraries given (default: styleirl_core), seeded from corpus/<corpus>/ with the dictionary
# <corpus>.dict, and LeakSanitizer suppressions from <corpus>.supp if there is one. The
# campaigns share the suite's fuzz budget: 45 s each at most.
#
# The suite's campaigns start from a fixed seed, so a run tries the same inputs in the same order
# on every machine (a slower machine stops earlier in that sequence, never elsewhere): the test
# result does not depend on luck. Exploring with new seeds is a separate, manual step
# (docs/testing.md, "Fuzzing"); each crash it finds is fixed and its input added to the corpus.
function(styleirl_fuzz_target name corpus)
  add_executable(${name} ${name}.cpp)
  set(libraries ${ARGN})
  if(NOT libraries)
    set(libraries styleirl_core)
  endif()
  target_link_libraries(${name} PRIVATE ${libraries})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  styleirl_warnings(${name})
  set(work_corpus ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus)
  file(MAKE_DIRECTORY ${work_corpus})
  add_test(NAME "fuzz: ${name}"
           COMMAND ${name} -seed=1 -runs=200000 -max_total_time=45 -timeout=10 -rss_limit_mb=2048
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/${corpus}.dict
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}-
                   ${work_corpus} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
  set_tests_properties("fuzz: ${name}" PROPERTIES LABELS core TIMEOUT 300)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${corpus}.supp)
    set_tests_properties("fuzz: ${name}" PROPERTIES ENVIRONMENT
                         "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/${corpus}.supp")
  endif()
endfunction()

styleirl_fuzz_target(fuzz_mdp_json mdp)
styleirl_fuzz_target(fuzz_demos_json demos)
styleirl_fuzz_target(fuzz_bvh bvh styleirl_motion_io)
styleirl_fuzz_target(fuzz_gltf gltf styleirl_motion_io)
styleirl_fuzz_target(fuzz_mdp_binary mdp_binary styleirl_mdp)
