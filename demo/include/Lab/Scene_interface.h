// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The scene as plugins see it (the shape of CGAL Lab's Scene_interface): a
// list of items, one of them selected.

#ifndef MANIFOLD_LAB_SCENE_INTERFACE_H
#define MANIFOLD_LAB_SCENE_INTERFACE_H

#include <Lab/Scene_item.h>

namespace Lab {

class Scene_interface
{
public:
  using Item_id = int;
  virtual ~Scene_interface() = default;
  // Adds `item` (the scene owns it) and selects it.
  virtual Item_id add_item(Scene_item* item) = 0;
  virtual void erase_item(Item_id id) = 0;
  virtual Scene_item* item(Item_id id) const = 0;
  virtual int number_of_items() const = 0;
  // The selected item, -1 if none.
  virtual Item_id main_selection_index() const = 0;
  virtual void set_selected_item(Item_id id) = 0;
  // Tells the scene that the item's data, color or visibility changed.
  virtual void item_changed(Item_id id) = 0;
};

} // namespace Lab

#endif // MANIFOLD_LAB_SCENE_INTERFACE_H
