// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a plugin of the lab implements: the four methods of CGAL Lab's
// plugin interface, so that a plugin moves there by a rename.

#ifndef MANIFOLD_LAB_PLUGIN_INTERFACE_H
#define MANIFOLD_LAB_PLUGIN_INTERFACE_H

#include <Lab/Messages_interface.h>
#include <Lab/Scene_interface.h>

#include <QAction>
#include <QList>
#include <QMainWindow>
#include <QtPlugin>

namespace Lab {

class Plugin_interface
{
public:
  virtual ~Plugin_interface() = default;
  // Called once, after loading: the plugin creates its actions.
  virtual void init(QMainWindow* main_window, Scene_interface* scene, Messages_interface* messages) = 0;
  // The actions the host puts in its Operations menu.
  virtual QList<QAction*> actions() const = 0;
  // Whether `action` can run on the scene's current selection.
  virtual bool applicable(QAction* action) const = 0;
  // Called before the host unloads the plugin.
  virtual void closure() {}
};

} // namespace Lab

#define Lab_plugin_interface_iid "org.manifold-reconstruction.Lab.PluginInterface/1.0"
Q_DECLARE_INTERFACE(Lab::Plugin_interface, Lab_plugin_interface_iid)

#endif // MANIFOLD_LAB_PLUGIN_INTERFACE_H
