#include "skeleton/skeleton_renderer.h"

#include <QFont>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <cstddef>

namespace kp::ui {

namespace {

constexpr float kBoneWidth = 4.0f, kTrailWidth = 2.5f, kGridWidth = 1.0f, kDropWidth = 1.5f;

// Points: discs, squares, diamonds, rings and the L/R glyphs, as point sprites.
const char* const kPointVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;
layout(location = 2) in float a_size;
layout(location = 3) in float a_shape;
layout(location = 4) in vec2 a_offset;
uniform mat4 u_mvp;
uniform vec2 u_viewport;
uniform float u_scale;
out vec4 v_colour;
flat out int v_shape;
void main() {
  vec4 p = u_mvp * vec4(a_position, 1.0);
  p.xy += a_offset * u_scale * 2.0 / u_viewport * p.w;
  p.z -= 0.002 * p.w;  // in front of the bones that end at the same point
  gl_Position = p;
  gl_PointSize = a_size * u_scale;
  v_colour = a_colour;
  v_shape = int(a_shape + 0.5);
})";

const char* const kPointFragment = R"(#version 330 core
in vec4 v_colour;
flat in int v_shape;
uniform sampler2D u_glyphs;
out vec4 o_colour;
void main() {
  vec2 c = gl_PointCoord * 2.0 - 1.0;
  vec4 rim = vec4(v_colour.rgb * 0.45, v_colour.a);
  if (v_shape == 0) {
    float r = length(c);
    if (r > 1.0) discard;
    o_colour = r > 0.7 ? rim : v_colour;
  } else if (v_shape == 1) {
    o_colour = max(abs(c.x), abs(c.y)) > 0.7 ? rim : v_colour;
  } else if (v_shape == 2) {
    float d = abs(c.x) + abs(c.y);
    if (d > 1.0) discard;
    o_colour = d > 0.7 ? rim : v_colour;
  } else if (v_shape == 3) {
    float r = length(c);
    if (r > 1.0 || r < 0.6) discard;
    o_colour = v_colour;
  } else {
    vec4 g = texture(u_glyphs, vec2((gl_PointCoord.x + float(v_shape - 4)) * 0.5, gl_PointCoord.y));
    if (g.a < 0.1) discard;
    o_colour = vec4(g.rgb * v_colour.rgb, g.a * v_colour.a);
  }
})";

const char* const kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_mvp;
out vec4 v_colour;
void main() {
  gl_Position = u_mvp * vec4(a_position, 1.0);
  v_colour = a_colour;
})";

// Each segment becomes a screen-aligned quad u_width pixels wide. Segments crossing the eye plane
// are cut first, or the division by w would throw their far end across the screen.
const char* const kLineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 u_viewport;
uniform float u_width;
in vec4 v_colour[];
out vec4 g_colour;
void main() {
  const float eps = 1e-3;
  vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
  if (a.w < eps && b.w < eps) return;
  if (a.w < eps) a = mix(a, b, (eps - a.w) / (b.w - a.w));
  else if (b.w < eps) b = mix(b, a, (eps - b.w) / (a.w - b.w));
  vec2 half_viewport = 0.5 * u_viewport;
  vec2 dir = b.xy / b.w * half_viewport - a.xy / a.w * half_viewport;
  dir = length(dir) < 1e-4 ? vec2(1.0, 0.0) : normalize(dir);
  vec2 n = vec2(-dir.y, dir.x) * (0.5 * u_width) / half_viewport;
  gl_Position = a + vec4(n * a.w, 0.0, 0.0); g_colour = v_colour[0]; EmitVertex();
  gl_Position = a - vec4(n * a.w, 0.0, 0.0); g_colour = v_colour[0]; EmitVertex();
  gl_Position = b + vec4(n * b.w, 0.0, 0.0); g_colour = v_colour[1]; EmitVertex();
  gl_Position = b - vec4(n * b.w, 0.0, 0.0); g_colour = v_colour[1]; EmitVertex();
  EndPrimitive();
})";

const char* const kLineFragment = R"(#version 330 core
in vec4 g_colour;
out vec4 o_colour;
void main() { o_colour = g_colour; })";

// "L" and "R" side by side, white with a dark outline so they read on any background; the
// shader tints the white with the side's colour.
QImage glyph_atlas() {
  QImage image(128, 64, QImage::Format_RGBA8888);
  image.fill(Qt::transparent);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  QFont font;
  font.setPixelSize(50);
  font.setBold(true);
  const char* const letters[] = {"L", "R"};  // symbols, not words: not translated
  for (int i = 0; i < 2; ++i) {
    QPainterPath path;
    path.addText(0, 0, font, QString::fromLatin1(letters[i]));
    const QRectF box = path.boundingRect();
    path.translate(64 * i + 32 - box.center().x(), 32 - box.center().y());
    painter.strokePath(path,
                       QPen(QColor(10, 10, 10), 8, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.fillPath(path, Qt::white);
  }
  return image;
}

std::unique_ptr<QOpenGLShaderProgram> link(const char* vertex, const char* geometry,
                                           const char* fragment, QString& error) {
  auto program = std::make_unique<QOpenGLShaderProgram>();
  bool ok = program->addShaderFromSourceCode(QOpenGLShader::Vertex, vertex);
  if (ok && geometry) ok = program->addShaderFromSourceCode(QOpenGLShader::Geometry, geometry);
  ok = ok && program->addShaderFromSourceCode(QOpenGLShader::Fragment, fragment) && program->link();
  if (!ok) {
    error = program->log();
    return nullptr;
  }
  return program;
}

}  // namespace

QString SkeletonRenderer::initialize(QOpenGLFunctions_3_3_Core* gl, float device_pixel_ratio) {
  gl_ = gl;
  dpr_ = device_pixel_ratio;
  QString error;
  points_ = link(kPointVertex, nullptr, kPointFragment, error);
  if (points_) lines_ = link(kLineVertex, kLineGeometry, kLineFragment, error);
  if (!points_ || !lines_) return error;

  for (auto [vao, buffer] :
       {std::pair{&grid_vao_, &grid_buffer_}, std::pair{&frame_vao_, &frame_buffer_}}) {
    if (!vao->create() || !buffer->create()) return QStringLiteral("vertex arrays unavailable");
    setUpVertexArray(*vao, *buffer);
  }
  frame_buffer_.setUsagePattern(QOpenGLBuffer::StreamDraw);

  const QImage atlas = glyph_atlas();
  gl_->glGenTextures(1, &glyph_texture_);
  gl_->glBindTexture(GL_TEXTURE_2D, glyph_texture_);
  // Row 0 of the image at t = 0: gl_PointCoord's origin is the sprite's top left, so the letters
  // come out upright.
  gl_->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, atlas.width(), atlas.height(), 0, GL_RGBA,
                    GL_UNSIGNED_BYTE, atlas.constBits());
  gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_->glBindTexture(GL_TEXTURE_2D, 0);
  return {};
}

void SkeletonRenderer::setUpVertexArray(QOpenGLVertexArrayObject& vao, QOpenGLBuffer& buffer) {
  vao.bind();
  buffer.bind();
  const GLsizei stride = sizeof(SceneVertex);
  const auto attribute = [&](GLuint index, GLint size, std::size_t offset) {
    gl_->glEnableVertexAttribArray(index);
    gl_->glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride,
                               reinterpret_cast<const void*>(offset));
  };
  attribute(0, 3, offsetof(SceneVertex, x));
  attribute(1, 4, offsetof(SceneVertex, r));
  attribute(2, 1, offsetof(SceneVertex, size));
  attribute(3, 1, offsetof(SceneVertex, shape));
  attribute(4, 2, offsetof(SceneVertex, offset_x));
  vao.release();
  buffer.release();
}

void SkeletonRenderer::setFloorGrid(const std::vector<SceneVertex>& grid) {
  if (!gl_) return;
  grid_buffer_.bind();
  grid_buffer_.allocate(grid.data(), int(grid.size() * sizeof(SceneVertex)));
  grid_buffer_.release();
  grid_count_ = int(grid.size());
}

void SkeletonRenderer::uploadFrame(const std::vector<SceneVertex>& vertices) {
  frame_buffer_.bind();
  const int count = int(vertices.size());
  if (count > frame_capacity_) {  // grows rarely: room for twice as much as needed now
    frame_capacity_ = std::max(1024, 2 * count);
    frame_buffer_.allocate(frame_capacity_ * int(sizeof(SceneVertex)));
  }
  if (count > 0) frame_buffer_.write(0, vertices.data(), count * int(sizeof(SceneVertex)));
  frame_buffer_.release();
}

void SkeletonRenderer::drawLines(VertexRange range, float width_px, const Eigen::Matrix4f& mvp,
                                 QSize viewport) {
  if (range.count < 2) return;
  lines_->bind();
  lines_->setUniformValue("u_mvp", QMatrix4x4(mvp.data()).transposed());
  lines_->setUniformValue("u_viewport",
                          QVector2D(float(viewport.width()), float(viewport.height())));
  lines_->setUniformValue("u_width", width_px * dpr_);
  gl_->glDrawArrays(GL_LINES, range.first, range.count);
}

void SkeletonRenderer::draw(const FrameGeometry& frame, const Eigen::Matrix4f& mvp,
                            QSize viewport) {
  if (!gl_ || !points_) return;
  gl_->glViewport(0, 0, viewport.width(), viewport.height());
  gl_->glEnable(GL_DEPTH_TEST);
  gl_->glDepthFunc(GL_LEQUAL);
  gl_->glEnable(GL_BLEND);
  gl_->glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_->glEnable(GL_PROGRAM_POINT_SIZE);

  grid_vao_.bind();
  drawLines({0, grid_count_}, kGridWidth, mvp, viewport);

  uploadFrame(frame.vertices);
  frame_vao_.bind();
  drawLines(frame.bones, kBoneWidth, mvp, viewport);
  gl_->glDepthMask(GL_FALSE);  // translucent: they must not hide what is drawn after them
  drawLines(frame.trails, kTrailWidth, mvp, viewport);
  drawLines(frame.com_drop, kDropWidth, mvp, viewport);
  gl_->glDepthMask(GL_TRUE);

  points_->bind();
  points_->setUniformValue("u_mvp", QMatrix4x4(mvp.data()).transposed());
  points_->setUniformValue("u_viewport",
                           QVector2D(float(viewport.width()), float(viewport.height())));
  points_->setUniformValue("u_scale", dpr_);
  points_->setUniformValue("u_glyphs", 0);
  gl_->glActiveTexture(GL_TEXTURE0);
  gl_->glBindTexture(GL_TEXTURE_2D, glyph_texture_);
  if (frame.markers.count > 0)
    gl_->glDrawArrays(GL_POINTS, frame.markers.first, frame.markers.count);
  gl_->glDisable(GL_DEPTH_TEST);  // labels always readable, on top of everything
  if (frame.labels.count > 0) gl_->glDrawArrays(GL_POINTS, frame.labels.first, frame.labels.count);
  frame_vao_.release();
  points_->release();
}

void SkeletonRenderer::release() {
  if (!gl_) return;
  if (glyph_texture_) gl_->glDeleteTextures(1, &glyph_texture_);
  glyph_texture_ = 0;
  grid_vao_.destroy();
  frame_vao_.destroy();
  grid_buffer_.destroy();
  frame_buffer_.destroy();
  points_.reset();
  lines_.reset();
  gl_ = nullptr;
}

}  // namespace kp::ui
