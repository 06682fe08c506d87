// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The host's scene: owns the items and shows them to an item list (a Qt
// list model: name, color, visibility check box).

#ifndef MANIFOLD_LAB_SCENE_H
#define MANIFOLD_LAB_SCENE_H

#include <Lab/Scene_interface.h>

#include <QAbstractListModel>

#include <memory>
#include <vector>

namespace Lab {

class Scene : public QAbstractListModel, public Scene_interface
{
  Q_OBJECT
public:
  explicit Scene(QObject* parent = nullptr) : QAbstractListModel(parent) {}

  Item_id add_item(Scene_item* item) override;
  void erase_item(Item_id id) override;
  Scene_item* item(Item_id id) const override;
  int number_of_items() const override { return int(items_.size()); }
  Item_id main_selection_index() const override { return selected_; }
  void set_selected_item(Item_id id) override;
  void item_changed(Item_id id) override;

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

Q_SIGNALS:
  // Something to draw changed.
  void changed();
  void selection_changed(int id);

private:
  std::vector<std::unique_ptr<Scene_item>> items_;
  Item_id selected_ = -1;
};

} // namespace Lab

#endif // MANIFOLD_LAB_SCENE_H
