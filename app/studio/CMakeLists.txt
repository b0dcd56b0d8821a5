# styleirl_studio_lib: the studio's window, docks, document, undo commands and workers, a
# library so the tests can drive it; styleirl-studio is main.cpp on top of it.
add_library(styleirl_studio_lib STATIC
  add_item.cpp
  add_style.cpp
  automation.cpp
  autosave.cpp
  blend_dock.cpp
  change_blend.cpp
  change_learn_settings.cpp
  change_settings.cpp
  clip_browser_dock.cpp
  compare_controller.cpp
  compare_dock.cpp
  compare_view.cpp
  demo_project.cpp
  distance_plot.cpp
  drive_controller.cpp
  drive_session.cpp
  drive_worker.cpp
  edit_examples.cpp
  environment_edit_tool.cpp
  environment_edits.cpp
  environment_editor.cpp
  environment_inspector.cpp
  environment_picking.cpp
  environment_shapes.cpp
  environment_templates.cpp
  edit_environment.cpp
  environments_dock.cpp
  example_edit_panel.cpp
  example_items.cpp
  examples_dock.cpp
  export_menu.cpp
  hazard_overlays.cpp
  help_dialogs.cpp
  helper_import.cpp
  inspector_dock.cpp
  learn_controller.cpp
  learn_inputs.cpp
  learn_session.cpp
  learn_worker.cpp
  learning_dock.cpp
  learning_dock_features.cpp
  log_dock.cpp
  main_window.cpp
  main_window_compare.cpp
  main_window_examples.cpp
  main_window_file.cpp
  main_window_menus.cpp
  main_window_environment.cpp
  main_window_preview.cpp
  mdp_cache.cpp
  motion_controller.cpp
  motion_worker.cpp
  playback.cpp
  playback_bar.cpp
  playback_clock.cpp
  preview_controller.cpp
  preview_dock.cpp
  preview_overlays.cpp
  project_document.cpp
  recording.cpp
  recording_log.cpp
  refinement_tracker.cpp
  scenario_items.cpp
  scenario_worker.cpp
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
# The studio, and every test that opens a project, imports motion through the styleirl program
# beside it (helper_import.h).
add_dependencies(styleirl_studio_lib styleirl)
target_link_libraries(styleirl_studio_lib PUBLIC styleirl_core styleirl_project styleirl_render_gl
                      styleirl_studio_input styleirl_import_helper
                      Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
target_compile_definitions(styleirl_studio_lib PRIVATE
  STYLEIRL_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
styleirl_warnings(styleirl_studio_lib)

add_executable(styleirl-studio main.cpp)
target_link_libraries(styleirl-studio PRIVATE styleirl_studio_lib)
styleirl_warnings(styleirl-studio)
