#pragma once
// GlMesh (render/ internal): one vertex array and buffer of interleaved (position, normal)
// floats, drawn as one glDrawArrays call. Made and freed with the caller's context current.

#include <memory>
#include <vector>

#include <QOpenGLBuffer>
#include <QOpenGLFunctions>
#include <QOpenGLVertexArrayObject>

namespace styleirl::render {

class GlMesh {
 public:
  // Replaces the mesh's vertices (six floats each).
  void upload(QOpenGLFunctions* gl, const std::vector<float>& vertices, GLenum mode);
  void draw(QOpenGLFunctions* gl);
  void release();

 private:
  std::unique_ptr<QOpenGLVertexArrayObject> vao_;
  std::unique_ptr<QOpenGLBuffer> vbo_;
  GLsizei count_ = 0;
  GLenum mode_ = GL_TRIANGLES;
};

}  // namespace styleirl::render
