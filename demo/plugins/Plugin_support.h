// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What both reconstruction plugins need: the selected point set, a plugin
// base with one action on it, a default intrinsic dimension, numbers written as a list.

#ifndef MANIFOLD_LAB_PLUGIN_SUPPORT_H
#define MANIFOLD_LAB_PLUGIN_SUPPORT_H

#include <Lab/Plugin_interface.h>

#include <CGAL/Simplicial_complex_d/Intrinsic_dimension.h>
#include <CGAL/Simplicial_complex_d/Neighbor_search_d.h>

#include <QString>

#include <algorithm>
#include <string>
#include <vector>

namespace Lab {

// The selected item when it is a whole point set (not landmarks, not a complex), else null.
inline Scene_item* selected_point_set(const Scene_interface& scene)
{
  Scene_item* item = scene.item(scene.main_selection_index());
  return item && item->is_point_set() ? item : nullptr;
}

// A plugin with one action, which applies to the selected point set; the
// plugin's `init()` calls `set_up()`, then connects the action.
class Point_set_plugin : public Plugin_interface
{
public:
  QList<QAction*> actions() const override { return {action_}; }
  bool applicable(QAction*) const override { return selected_point_set(*scene_) != nullptr; }

protected:
  // `lab_name` names the action for the host's --run-plugin.
  void set_up(QMainWindow* main_window, Scene_interface* scene, Messages_interface* messages, const QString& text,
              const char* lab_name)
  {
    main_window_ = main_window;
    scene_ = scene;
    messages_ = messages;
    action_ = new QAction(text, main_window);
    action_->setProperty("lab_name", lab_name);
  }

  QMainWindow* main_window_ = nullptr;
  Scene_interface* scene_ = nullptr;
  Messages_interface* messages_ = nullptr;
  QAction* action_ = nullptr;
};

// The estimated intrinsic dimension, in [1, max] (2 when there are too few
// points to estimate it), and the warning when 10, 20 and 40 neighbors
// disagree, as in the tools.
struct Estimated_dimension
{
  int k = 2;
  std::string warning;
};

inline Estimated_dimension default_intrinsic_dimension(const CGAL::Simplicial_complex_d::Point_cloud_d& points, int max)
{
  Estimated_dimension e;
  if(points.size() > 21) {
    const CGAL::Simplicial_complex_d::Neighbor_search_d search(points);
    const auto across = CGAL::Simplicial_complex_d::estimate_intrinsic_dimension_across_scales(points, search, std::max(1, max));
    e.k = across.estimate.dimension;
    e.warning = across.warning;
  }
  e.k = std::clamp(e.k, 1, std::max(1, max));
  return e;
}

inline QString numbers(const std::vector<std::size_t>& v)
{
  QString s;
  for(std::size_t x : v) s += (s.isEmpty() ? "" : " ") + QString::number(x);
  return s;
}

} // namespace Lab

#endif // MANIFOLD_LAB_PLUGIN_SUPPORT_H
