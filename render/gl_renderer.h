#pragma once
// GlRenderer: draws a Scene with OpenGL 3.3 core through QOpenGLFunctions (QtGui and QtOpenGL
// only, no widgets). The owner makes a context current and calls initialize() once (it
// compiles the shaders and uploads the unit meshes), draw() every frame into the bound
// framebuffer, and release() while the context is still current, before it is destroyed
// (QOpenGLWidget: from initializeGL, paintGL, and the context's aboutToBeDestroyed).
//
// Drawing: the ground and its grid, goal regions (translucent), obstacles and the limbs (each
// a cylinder between two spheres, Lambert with a hemisphere ambient), and their shadows
// projected along the scene's light onto the ground, blended once per pixel (stencil).

#include <memory>

#include <QOpenGLFunctions>
#include <QString>

#include "render/camera.h"
#include "render/scene.h"

class QOpenGLShaderProgram;

namespace styleirl::render {

class GlRenderer : protected QOpenGLFunctions {
 public:
  GlRenderer();
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // False, with the reason in *error, when shaders do not compile or link.
  bool initialize(QString* error);
  bool initialized() const;
  // GL_VENDOR and GL_RENDERER of the context initialize() ran in.
  QString renderer_name() const;
  // Viewport of width x height device pixels.
  void draw(const Scene& scene, const OrbitCamera& camera, int width, int height);
  void release();

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace styleirl::render
