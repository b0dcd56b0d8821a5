cmake_minimum_required(VERSION 3.25)
project(StyleIRL VERSION 0.1.0 LANGUAGES CXX)

# Layers, in dependency order: core (no Qt, no GL) <- render <- app.
# Each layer is its own target; a lower layer never links a higher one.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()

option(STYLEIRL_WERROR "Treat compiler warnings as errors" OFF)
option(STYLEIRL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STYLEIRL_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(STYLEIRL_BUILD_TESTS "Build the test suite" ON)
option(STYLEIRL_STUDIO "Build render/ and the desktop studio (Qt 6, OpenGL)" ON)

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(assimp REQUIRED)
find_package(Qhull REQUIRED)  # reentrant C API (Qhull::qhull_r), used by core/learn
# QtCore for app/project (the project file, read by the CLI and the studio); render/ (QtGui,
# QtOpenGL) and app/studio (QtWidgets); QtTest for the studio's tests.
find_package(Qt6 REQUIRED COMPONENTS Core)
if(STYLEIRL_STUDIO)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test)
endif()

add_subdirectory(core)
if(STYLEIRL_STUDIO)
  add_subdirectory(render)
endif()
add_subdirectory(app)

if(STYLEIRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# cmake --install: the programs, the bundled assets (found by an installed styleirl at
# PREFIX/share/styleirl/assets), and the docs.
include(GNUInstallDirs)
install(TARGETS styleirl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(STYLEIRL_STUDIO)
  install(TARGETS styleirl-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/styleirl/assets)
install(FILES LICENSE README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
