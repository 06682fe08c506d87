// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "Scene.h"

#include <QPixmap>

namespace Lab {

Scene::Item_id Scene::add_item(Scene_item* item)
{
  const int row = int(items_.size());
  beginInsertRows(QModelIndex(), row, row);
  items_.emplace_back(item);
  endInsertRows();
  set_selected_item(row);
  Q_EMIT changed();
  return row;
}

void Scene::erase_item(Item_id id)
{
  if(id < 0 || id >= number_of_items()) return;
  beginRemoveRows(QModelIndex(), id, id);
  items_.erase(items_.begin() + id);
  endRemoveRows();
  if(selected_ >= number_of_items()) set_selected_item(number_of_items() - 1);
  Q_EMIT changed();
}

Scene_item* Scene::item(Item_id id) const
{
  return id >= 0 && id < number_of_items() ? items_[std::size_t(id)].get() : nullptr;
}

void Scene::set_selected_item(Item_id id)
{
  selected_ = id;
  Q_EMIT selection_changed(id);
}

void Scene::item_changed(Item_id id)
{
  Q_EMIT dataChanged(index(id), index(id));
  Q_EMIT changed();
}

int Scene::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : number_of_items(); }

QVariant Scene::data(const QModelIndex& index, int role) const
{
  const Scene_item* it = item(index.row());
  if(!it) return {};
  switch(role) {
  case Qt::DisplayRole: return it->name();
  case Qt::ToolTipRole: return it->description();
  case Qt::CheckStateRole: return it->visible() ? Qt::Checked : Qt::Unchecked;
  case Qt::DecorationRole: {
    QPixmap swatch(14, 14);
    swatch.fill(it->color());
    return swatch;
  }
  default: return {};
  }
}

bool Scene::setData(const QModelIndex& index, const QVariant& value, int role)
{
  Scene_item* it = item(index.row());
  if(!it || role != Qt::CheckStateRole) return false;
  it->set_visible(value.toInt() == Qt::Checked);
  item_changed(index.row());
  return true;
}

Qt::ItemFlags Scene::flags(const QModelIndex& index) const
{
  return index.isValid() ? Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable : Qt::NoItemFlags;
}

} // namespace Lab
