# styleirl_studio_lib: the studio's window, docks, document, undo commands and workers, a
# library so the tests can drive it; styleirl-studio is main.cpp on top of it.
add_library(styleirl_studio_lib STATIC
  automation.cpp
  change_settings.cpp
  clip_browser_dock.cpp
  environment_shapes.cpp
  environments_dock.cpp
  examples_dock.cpp
  export_menu.cpp
  help_dialogs.cpp
  inspector_dock.cpp
  log_dock.cpp
  main_window.cpp
  main_window_file.cpp
  main_window_menus.cpp
  motion_controller.cpp
  motion_worker.cpp
  playback.cpp
  playback_bar.cpp
  playback_clock.cpp
  project_document.cpp
  section_dock.cpp
  studio_app.cpp
  studio_log.cpp
  studio_options.cpp
  studio_paths.cpp
  styles_dock.cpp
  undo_dock.cpp
  viewport_widget.cpp
  wander_path.cpp
)
set_target_properties(styleirl_studio_lib PROPERTIES AUTOMOC ON)
target_link_libraries(styleirl_studio_lib PUBLIC styleirl_core styleirl_project styleirl_render_gl
                      Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
target_compile_definitions(styleirl_studio_lib PRIVATE
  STYLEIRL_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
styleirl_warnings(styleirl_studio_lib)

add_executable(styleirl-studio main.cpp)
target_link_libraries(styleirl-studio PRIVATE styleirl_studio_lib)
styleirl_warnings(styleirl-studio)
