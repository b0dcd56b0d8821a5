#include "render/gl_mesh.h"

namespace styleirl::render {

void GlMesh::upload(QOpenGLFunctions* gl, const std::vector<float>& vertices, GLenum mode) {
  if (!vao_) {
    vao_ = std::make_unique<QOpenGLVertexArrayObject>();
    vao_->create();
    vbo_ = std::make_unique<QOpenGLBuffer>(QOpenGLBuffer::VertexBuffer);
    vbo_->create();
  }
  vao_->bind();
  vbo_->bind();
  vbo_->allocate(vertices.data(), static_cast<int>(vertices.size() * sizeof(float)));
  const GLsizei stride = 6 * sizeof(float);
  gl->glEnableVertexAttribArray(0);
  gl->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  gl->glEnableVertexAttribArray(1);
  gl->glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(3 * sizeof(float)));
  vao_->release();
  vbo_->release();
  count_ = static_cast<GLsizei>(vertices.size() / 6);
  mode_ = mode;
}

void GlMesh::draw(QOpenGLFunctions* gl) {
  if (!vao_ || count_ == 0) return;
  vao_->bind();
  gl->glDrawArrays(mode_, 0, count_);
  vao_->release();
}

void GlMesh::release() {
  if (vbo_) vbo_->destroy();
  if (vao_) vao_->destroy();
  vbo_.reset();
  vao_.reset();
  count_ = 0;
}

}  // namespace styleirl::render
