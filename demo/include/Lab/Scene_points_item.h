// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A point set, or a subset of another item's points (landmarks).

#ifndef MANIFOLD_LAB_SCENE_POINTS_ITEM_H
#define MANIFOLD_LAB_SCENE_POINTS_ITEM_H

#include <Lab/Scene_item.h>

#include <numeric>

namespace Lab {

class Scene_points_item : public Scene_item
{
public:
  // All the points.
  Scene_points_item(QString name, Shared_points points)
    : Scene_item(std::move(name), points, QColor(40, 90, 200))
  {
    drawing_.points.resize(points->size());
    std::iota(drawing_.points.begin(), drawing_.points.end(), std::uint32_t(0));
  }
  // The points of indices `subset` (landmarks), drawn larger.
  Scene_points_item(QString name, Shared_points points, const std::vector<std::size_t>& subset)
    : Scene_item(std::move(name), std::move(points), QColor(230, 140, 0)), subset_(true)
  {
    drawing_.points.assign(subset.begin(), subset.end());
  }

  // A whole point set, not some of its points only (landmarks).
  bool is_point_set() const override { return !subset_; }

  std::size_t size() const { return drawing_.points.size(); }
  QString description() const override
  {
    return QString("%1 points in R^%2%3").arg(size()).arg(points().dimension()).arg(normals().empty() ? "" : ", with normals");
  }
  const Item_drawing& drawing() const override { return drawing_; }
  std::vector<Drawing_batch> draw(const Projector& at) const override { return batches_of(drawing_, subset_ ? 7.f : 3.f, at); }

private:
  Item_drawing drawing_;
  bool subset_ = false;
};

} // namespace Lab

#endif // MANIFOLD_LAB_SCENE_POINTS_ITEM_H
