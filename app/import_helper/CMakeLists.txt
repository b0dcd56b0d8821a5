# styleirl_import_helper: motion import in a child process (the CLI's `motion import`), for the
# studio. Core-free: it links no part of core, so Assimp stays out of the calling process.
add_library(styleirl_import_helper STATIC import_helper.cpp)
target_include_directories(styleirl_import_helper PUBLIC ${PROJECT_SOURCE_DIR})
styleirl_warnings(styleirl_import_helper)
