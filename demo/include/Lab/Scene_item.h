// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An item of the scene: points of R^D (shared with other items), what of
// them is drawn (points, edges, triangles, and the marked ones, drawn in
// red), a name, a color and a visibility.

#ifndef MANIFOLD_LAB_SCENE_ITEM_H
#define MANIFOLD_LAB_SCENE_ITEM_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <QColor>
#include <QString>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace Lab {

using Shared_points = std::shared_ptr<const CGAL::Simplicial_complex_d::Point_cloud_d>;

// Indices into the item's points: single points, pairs, triples.
struct Item_drawing
{
  std::vector<std::uint32_t> points, edges, triangles, marked_edges, marked_triangles;
  std::vector<std::uint32_t> boundary_edges, boundary_triangles;  // of the boundary facets, in a color of their own
};

class Scene_item
{
public:
  enum class Kind { points, landmarks, complex };

  Scene_item(Kind kind, QString name, Shared_points points, QColor color)
    : kind_(kind), name_(std::move(name)), points_(std::move(points)), color_(color) {}
  virtual ~Scene_item() = default;

  Kind kind() const { return kind_; }
  const QString& name() const { return name_; }
  void set_name(const QString& name) { name_ = name; }
  QColor color() const { return color_; }
  void set_color(QColor color) { color_ = color; }
  bool visible() const { return visible_; }
  void set_visible(bool visible) { visible_ = visible; }
  const CGAL::Simplicial_complex_d::Point_cloud_d& points() const { return *points_; }
  const Shared_points& shared_points() const { return points_; }
  // A line for the item list's tool tip.
  virtual QString description() const = 0;
  virtual const Item_drawing& drawing() const = 0;

private:
  Kind kind_;
  QString name_;
  Shared_points points_;
  QColor color_;
  bool visible_ = true;
};

} // namespace Lab

#endif // MANIFOLD_LAB_SCENE_ITEM_H
