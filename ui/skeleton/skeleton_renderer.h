#pragma once
// Draws a SkeletonScene's vertices with OpenGL 3.3 core: the floor grid from a static buffer, a
// frame's markers, labels, bones and trails from one dynamic buffer that is only re-filled per
// frame (glBufferSubData), never re-created unless a frame needs more room than ever before.
// Thick lines come from a geometry shader (core profiles have no wide lines).
#include <QOpenGLBuffer>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QSize>
#include <QString>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "skeleton/skeleton_scene.h"

namespace kp::ui {

class SkeletonRenderer {
public:
  // With the widget's 3.3 core context current. Returns an empty string, or what went wrong.
  QString initialize(QOpenGLFunctions_3_3_Core* gl, float device_pixel_ratio);
  void setFloorGrid(const std::vector<SceneVertex>& grid);
  void draw(const FrameGeometry& frame, const Eigen::Matrix4f& view_projection, QSize viewport_px);
  // With the same context current, before it goes away.
  void release();

private:
  void uploadFrame(const std::vector<SceneVertex>& vertices);
  void setUpVertexArray(QOpenGLVertexArrayObject& vao, QOpenGLBuffer& buffer);
  void drawLines(VertexRange range, float width_px, const Eigen::Matrix4f& mvp, QSize viewport);

  QOpenGLFunctions_3_3_Core* gl_ = nullptr;
  float dpr_ = 1.0f;
  std::unique_ptr<QOpenGLShaderProgram> points_, lines_;
  QOpenGLVertexArrayObject grid_vao_, frame_vao_;
  QOpenGLBuffer grid_buffer_{QOpenGLBuffer::VertexBuffer},
      frame_buffer_{QOpenGLBuffer::VertexBuffer};
  int grid_count_ = 0;
  int frame_capacity_ = 0;  // vertices the dynamic buffer holds
  unsigned glyph_texture_ = 0;
};

}  // namespace kp::ui
