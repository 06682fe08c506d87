// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "Viewer.h"

#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace Lab {

namespace {

const char* vertex_shader = R"(
attribute vec3 position;
attribute vec3 normal;
uniform mat4 mvp;
uniform mat3 normal_matrix;
uniform vec4 color;
uniform float lit;
uniform float point_size;
uniform float depth_bias;
varying vec4 shade;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
  gl_Position.z -= depth_bias * gl_Position.w;  // overlays drawn in front of what they lie on
  gl_PointSize = point_size;
  vec3 n = normal_matrix * normal;
  float light = dot(n, n) > 0.0 ? abs(normalize(n).z) : 1.0;
  shade = vec4(color.rgb * mix(1.0, 0.35 + 0.65 * light, lit), color.a);
})";

const char* fragment_shader = R"(
varying vec4 shade;
void main() { gl_FragColor = shade; })";

} // namespace

Viewer::Viewer(Scene* scene, QWidget* parent) : QOpenGLWidget(parent), scene_(scene)
{
  setMinimumSize(400, 300);
  rotation_ = QQuaternion::fromAxisAndAngle(1, 0, 0, -35) * QQuaternion::fromAxisAndAngle(0, 0, 1, -20);  // a view from above the xy-plane
  connect(scene_, &Scene::changed, this, &Viewer::rebuild);
}

void Viewer::initializeGL()
{
  initializeOpenGLFunctions();
  program_.addShaderFromSourceCode(QOpenGLShader::Vertex, vertex_shader);
  program_.addShaderFromSourceCode(QOpenGLShader::Fragment, fragment_shader);
  program_.bindAttributeLocation("position", 0);
  program_.bindAttributeLocation("normal", 1);
  program_.link();
}

void Viewer::rebuild()
{
  batches_.clear();
  for(int i = 0; i < scene_->number_of_items(); ++i)
    if(scene_->item(i)->visible()) add_item(*scene_->item(i));
  update();
}

void Viewer::add_item(const Scene_item& item)
{
  // The item draws itself; the viewer gives it the projection and renders what it gets.
  for(Drawing_batch& b : item.draw([this](const double* p, std::size_t D) { return projection_(p, D); }))
    batches_.push_back(std::move(b));
}

void Viewer::fit_to_scene()
{
  framed_ = false;
  fit_to([](const Drawing_batch&) { return true; });
}

bool Viewer::frame_problems()
{
  fit_to_scene();
  const float scene = radius_;
  const QVector3D scene_center = center_;
  if(!fit_to([](const Drawing_batch& b) { return b.overlay; })) return false;
  // Some of the surface around them, however small they are, seen from the
  // side away from the scene's center (from outside, on most shapes).
  radius_ = std::max(radius_, 0.2f * scene);
  distance_ = 2.6f * radius_;
  // The view axis: the marked triangles' normals, each turned away from the
  // scene's center, summed; their edges' when they have no triangle.
  const QVector3D out = center_ - scene_center;
  QVector3D axis;
  for(const Drawing_batch& b : batches_)
    if(b.overlay)
      for(std::size_t i = 0; i + 2 < b.triangle_normals.size(); i += 9) {
        const QVector3D n(b.triangle_normals[i], b.triangle_normals[i + 1], b.triangle_normals[i + 2]);
        axis += QVector3D::dotProduct(n, out) < 0 ? -n : n;
      }
  if(axis.length() < 1e-6f) axis = out;
  if(axis.length() > 1e-6f * scene) rotation_ = QQuaternion::rotationTo(axis / axis.length(), QVector3D(0, 0, 1));
  framed_ = true;  // and drawn through what is in front of them, where folds hide them
  update();
  return true;
}

void Viewer::show_only_problems(bool only)
{
  only_problems_ = only;
  update();
}

bool Viewer::fit_to(const std::function<bool(const Drawing_batch&)>& take)
{
  QVector3D lo(1, 1, 1), hi(-1, -1, -1);
  bool any = false;
  auto extend = [&](const std::vector<float>& v) {
    for(std::size_t i = 0; i + 2 < v.size(); i += 3) {
      const QVector3D p(v[i], v[i + 1], v[i + 2]);
      if(!any) { lo = hi = p; any = true; }
      lo = QVector3D(std::min(lo.x(), p.x()), std::min(lo.y(), p.y()), std::min(lo.z(), p.z()));
      hi = QVector3D(std::max(hi.x(), p.x()), std::max(hi.y(), p.y()), std::max(hi.z(), p.z()));
    }
  };
  for(const Drawing_batch& b : batches_)
    if(take(b)) { extend(b.triangles); extend(b.lines); extend(b.points); }
  center_ = any ? (lo + hi) / 2 : QVector3D();
  radius_ = any ? std::max(1e-6f, (hi - lo).length() / 2) : 1.f;
  distance_ = 2.6f * radius_;
  pan_ = QVector3D();
  update();
  return any;
}

void Viewer::draw(const std::vector<float>& positions, const std::vector<float>* normals, GLenum mode, QColor color, float size)
{
  if(positions.empty()) return;
  program_.setUniformValue("color", color);
  program_.setUniformValue("lit", normals ? 1.f : 0.f);
  program_.setUniformValue("point_size", size);
  program_.enableAttributeArray(0);
  program_.setAttributeArray(0, positions.data(), 3);
  if(normals) {
    program_.enableAttributeArray(1);
    program_.setAttributeArray(1, normals->data(), 3);
  } else {
    program_.disableAttributeArray(1);
    program_.setAttributeValue(1, 0.f, 0.f, 1.f);
  }
  glDrawArrays(mode, 0, GLsizei(positions.size() / 3));
}

void Viewer::paintGL()
{
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(0x8642);  // GL_PROGRAM_POINT_SIZE: the shader sets the point size
  QMatrix4x4 projection, view;
  projection.perspective(35.f, float(width()) / float(std::max(1, height())), distance_ / 100, distance_ + 4 * radius_);
  view.translate(pan_ + QVector3D(0, 0, -distance_));
  view.rotate(rotation_);
  view.translate(-center_);
  program_.bind();
  program_.setUniformValue("mvp", projection * view);
  program_.setUniformValue("normal_matrix", view.normalMatrix());
  // The items, faded when only the problems are shown; then the overlays
  // over them: pulled toward the viewer (they lie on the same triangles and
  // edges, which would hide them), with wide lines, and through everything
  // when only they are shown or they were framed.
  program_.setUniformValue("depth_bias", 0.f);
  for(const Drawing_batch& b : batches_) {
    if(b.overlay) continue;
    const QColor color = only_problems_ ? QColor::fromRgbF(0.85f + 0.15f * b.color.redF(), 0.85f + 0.15f * b.color.greenF(),
                                                           0.85f + 0.15f * b.color.blueF())
                                        : b.color;
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.f, 1.f);  // the edges drawn over their triangles
    draw(b.triangles, &b.triangle_normals, GL_TRIANGLES, color, 1);
    glDisable(GL_POLYGON_OFFSET_FILL);
    draw(b.lines, nullptr, GL_LINES, b.triangles.empty() || only_problems_ ? color : color.darker(170), 1);
    draw(b.points, nullptr, GL_POINTS, color, b.point_size);
  }
  if(only_problems_ || framed_) glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  program_.setUniformValue("depth_bias", 2e-4f);
  glLineWidth(3.f);
  for(const Drawing_batch& b : batches_) {
    if(!b.overlay) continue;
    draw(b.triangles, &b.triangle_normals, GL_TRIANGLES, b.color, 1);
    draw(b.lines, nullptr, GL_LINES, b.color, 1);
    draw(b.points, nullptr, GL_POINTS, b.color, b.point_size + 2);
  }
  glLineWidth(1.f);
  glDepthFunc(GL_LESS);
  glEnable(GL_DEPTH_TEST);
  program_.release();
}

void Viewer::mousePressEvent(QMouseEvent* e) { last_ = e->pos(); }

void Viewer::mouseMoveEvent(QMouseEvent* e)
{
  const QPoint delta = e->pos() - last_;
  last_ = e->pos();
  if(e->buttons() & Qt::LeftButton) {
    const QVector3D axis(float(delta.y()), float(delta.x()), 0);
    if(axis.length() > 0) rotation_ = QQuaternion::fromAxisAndAngle(axis.normalized(), axis.length() * 0.4f) * rotation_;
  } else if(e->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    const float scale = distance_ / float(std::max(1, height()));
    pan_ += QVector3D(float(delta.x()) * scale, -float(delta.y()) * scale, 0);
  }
  update();
}

void Viewer::wheelEvent(QWheelEvent* e)
{
  distance_ *= std::pow(0.999f, float(e->angleDelta().y()));
  distance_ = std::clamp(distance_, radius_ * 0.05f, radius_ * 50.f);
  update();
}

} // namespace Lab
