// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The 3D viewer: draws the visible items of the scene through the
// projection; left button orbits, right button pans, the wheel zooms.

#ifndef MANIFOLD_LAB_VIEWER_H
#define MANIFOLD_LAB_VIEWER_H

#include "Projection.h"
#include "Scene.h"

#include <QMatrix4x4>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLWidget>
#include <QQuaternion>

#include <functional>

namespace Lab {

class Viewer : public QOpenGLWidget, protected QOpenGLFunctions
{
  Q_OBJECT
public:
  Viewer(Scene* scene, QWidget* parent = nullptr);
  Projection& projection() { return projection_; }
  bool showing_only_problems() const { return only_problems_; }

public Q_SLOTS:
  // Centers the visible items and zooms to see them all.
  void fit_to_scene();
  // Rebuilds what is drawn from the scene (its items or the projection changed).
  void rebuild();
  // Only the overlays (marked simplices, boundary facets), seen through a
  // faded rest, or everything as it is.
  void show_only_problems(bool only);
  // Centers and zooms on the overlays, seen along their normals and drawn
  // through what hides them until the next fit_to_scene(); false when there are none.
  bool frame_problems();

protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

private:
  void add_item(const Scene_item& item);
  // Centers and zooms on the batches for which `take` holds; false when they are empty.
  bool fit_to(const std::function<bool(const Drawing_batch&)>& take);
  void draw(const std::vector<float>& positions, const std::vector<float>* normals, GLenum mode, QColor color, float size);

  Scene* scene_;
  Projection projection_;
  std::vector<Drawing_batch> batches_;  // of the visible items, as they drew themselves
  QOpenGLShaderProgram program_;
  QVector3D center_;
  float radius_ = 1, distance_ = 3;
  QQuaternion rotation_;
  QVector3D pan_;
  QPoint last_;
  bool only_problems_ = false;
  bool framed_ = false;  // by frame_problems(), until the next fit_to_scene()
};

} // namespace Lab

#endif // MANIFOLD_LAB_VIEWER_H
