# styleirl_studio_input: the studio's input sources (gamepad through SDL2, keyboard, input
# script) and the recording journal, a library the studio links and the tests drive without a
# window. SDL stays here: core/ never sees it.
find_package(SDL2 REQUIRED)
add_library(styleirl_studio_input STATIC
  gamepad_source.cpp
  input_mixer.cpp
  input_poller.cpp
  input_state.cpp
  keyboard_source.cpp
  recording_journal.cpp
  script_source.cpp
)
set_target_properties(styleirl_studio_input PROPERTIES AUTOMOC ON)
target_include_directories(styleirl_studio_input PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(styleirl_studio_input PUBLIC Qt6::Core Qt6::Gui PRIVATE SDL2::SDL2)
styleirl_warnings(styleirl_studio_input)
