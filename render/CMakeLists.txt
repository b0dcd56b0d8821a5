# render/: the drawing layer, on core only.
# styleirl_render_scene: Scene, SceneBuilder, the orbit camera and CPU picking; plain C++, no Qt,
# no GL, testable without a display.
add_library(styleirl_render_scene STATIC
  scene_builder.cpp
  camera.cpp
  picking.cpp
  meshes.cpp
)
target_link_libraries(styleirl_render_scene PUBLIC styleirl_motion_base)
styleirl_warnings(styleirl_render_scene)

# styleirl_render_gl: the OpenGL 3.3 core renderer through QOpenGLFunctions (QtGui, QtOpenGL;
# never QtWidgets).
add_library(styleirl_render_gl STATIC
  gl_renderer.cpp
  gl_mesh.cpp
)
target_link_libraries(styleirl_render_gl PUBLIC styleirl_render_scene Qt6::Gui Qt6::OpenGL)
styleirl_warnings(styleirl_render_gl)
