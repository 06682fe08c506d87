// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An item of the scene: points of R^D (shared with other items), a name, a
// color and a visibility; it draws itself, as CGAL Lab's items do, into
// batches of projected geometry that the viewer only renders.

#ifndef MANIFOLD_LAB_SCENE_ITEM_H
#define MANIFOLD_LAB_SCENE_ITEM_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <QColor>
#include <QString>
#include <QVector3D>

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace Lab {

using Shared_points = std::shared_ptr<const CGAL::Simplicial_complex_d::Point_cloud_d>;
using Shared_faces = std::shared_ptr<const std::vector<std::vector<CGAL::Simplicial_complex_d::Vertex_id>>>;

// Indices into the item's points: single points, pairs, triples.
struct Item_drawing
{
  std::vector<std::uint32_t> points, edges, triangles, marked_edges, marked_triangles;
  std::vector<std::uint32_t> boundary_edges, boundary_triangles;  // of the boundary facets, in a color of their own
};

// Projected geometry in one color: flat-shaded triangles (three corners
// each, with their normal), lines (two ends each) and points. An overlay
// (marked simplices, boundary facets) is drawn after the rest, over it.
struct Drawing_batch
{
  std::vector<float> triangles, triangle_normals, lines, points;
  QColor color;
  float point_size = 3;
  bool overlay = false;
};

// Where a point of R^D is drawn (the viewer's projection).
using Projector = std::function<QVector3D(const double* point, std::size_t dimension)>;

class Scene_item
{
public:
  Scene_item(QString name, Shared_points points, QColor color)
    : name_(std::move(name)), points_(std::move(points)), color_(color) {}
  virtual ~Scene_item() = default;

  const QString& name() const { return name_; }
  void set_name(const QString& name) { name_ = name; }
  QColor color() const { return color_; }
  void set_color(QColor color) { color_ = color; }
  bool visible() const { return visible_; }
  void set_visible(bool visible) { visible_ = visible; }
  const CGAL::Simplicial_complex_d::Point_cloud_d& points() const { return *points_; }
  const Shared_points& shared_points() const { return points_; }
  // The normals of the points, when the file gave them (none: an empty cloud).
  const CGAL::Simplicial_complex_d::Point_cloud_d& normals() const { return normals_ ? *normals_ : no_normals(); }
  void set_normals(Shared_points normals) { normals_ = std::move(normals); }
  // The faces of the mesh the points are the vertices of, when the file gave them (else null).
  const Shared_faces& mesh_faces() const { return faces_; }
  void set_mesh_faces(Shared_faces faces) { faces_ = std::move(faces); }
  // A line for the item list's tool tip.
  virtual QString description() const = 0;
  virtual const Item_drawing& drawing() const = 0;
  // Its batches, projected by `at`.
  virtual std::vector<Drawing_batch> draw(const Projector& at) const = 0;
  // What it is, asked of the item itself: an item made in one plugin is
  // read in another, where a dynamic_cast can fail (each plugin has its own
  // copy of the header-only item classes' type information).
  // A whole point set (not a subset, such as landmarks)?
  virtual bool is_point_set() const { return false; }
  // Its complex, if it is one.
  virtual const CGAL::Simplicial_complex_d::Abstract_simplicial_complex* as_complex() const { return nullptr; }
  // The colors of the marked simplices (inconsistent or cut out) and of the boundary facets.
  static QColor marked_color() { return QColor(220, 30, 30); }
  static QColor boundary_color() { return QColor(30, 90, 220); }

protected:
  // The batches of `d`: the item's color (points of size `point_size`), then
  // the marked simplices in red and the boundary facets in blue.
  std::vector<Drawing_batch> batches_of(const Item_drawing& d, float point_size, const Projector& project) const
  {
    auto at = [&](std::uint32_t v) { return project(points_->point(v), points_->dimension()); };
    auto push = [](std::vector<float>& out, const QVector3D& p) { out.insert(out.end(), {p.x(), p.y(), p.z()}); };
    std::vector<Drawing_batch> out;
    auto add = [&](const std::vector<std::uint32_t>& triangles, const std::vector<std::uint32_t>& edges, QColor color) {
      Drawing_batch b;
      b.color = color;
      for(std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const QVector3D p = at(triangles[t]), q = at(triangles[t + 1]), r = at(triangles[t + 2]);
        // Not QVector3D::normalized(), which gives 0 below a fixed length:
        // the small triangles of a small shape would then be drawn black.
        const QVector3D c = QVector3D::crossProduct(q - p, r - p);
        const float length = c.length();
        const QVector3D n = length > 0 ? c / length : QVector3D(0, 0, 1);
        for(const QVector3D& x : {p, q, r}) { push(b.triangles, x); push(b.triangle_normals, n); }
      }
      for(std::uint32_t v : edges) push(b.lines, at(v));
      out.push_back(std::move(b));
    };
    add(d.triangles, d.edges, color_);
    for(std::uint32_t v : d.points) push(out.back().points, at(v));
    out.back().point_size = point_size;
    if(!d.marked_triangles.empty() || !d.marked_edges.empty()) {
      add(d.marked_triangles, d.marked_edges, marked_color());
      out.back().overlay = true;
    }
    if(!d.boundary_triangles.empty() || !d.boundary_edges.empty()) {
      add(d.boundary_triangles, d.boundary_edges, boundary_color());
      out.back().overlay = true;
    }
    return out;
  }

private:
  static const CGAL::Simplicial_complex_d::Point_cloud_d& no_normals()
  {
    static const CGAL::Simplicial_complex_d::Point_cloud_d none;
    return none;
  }

  QString name_;
  Shared_points points_;
  Shared_points normals_;
  Shared_faces faces_;
  QColor color_;
  bool visible_ = true;
};

} // namespace Lab

#endif // MANIFOLD_LAB_SCENE_ITEM_H
