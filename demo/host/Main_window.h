// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The host's window: the viewer, the item list, the messages panel, the
// File, View and Operations menus; it loads the plugins, and reads and
// writes files through the file plugins.

#ifndef MANIFOLD_LAB_MAIN_WINDOW_H
#define MANIFOLD_LAB_MAIN_WINDOW_H

#include "Messages_panel.h"
#include "Scene.h"
#include "Viewer.h"

#include <Lab/Io_plugin_interface.h>
#include <Lab/Plugin_interface.h>

#include <QListView>
#include <QMainWindow>
#include <QMenu>

#include <vector>

namespace Lab {

class Main_window : public QMainWindow
{
  Q_OBJECT
public:
  Main_window();
  ~Main_window() override;

  Scene& scene() { return *scene_; }
  Viewer& viewer() { return *viewer_; }
  Messages_panel& messages() { return *messages_; }
  // Loads the plugins of `directory` (operations and file plugins); returns how many.
  int load_plugins(const QString& directory);
  // The plugin action named `name` (its "lab_name" property), or null.
  QAction* plugin_action(const QString& name) const;
  // Reads a point file into a new item through a file plugin; false (and an error message) on failure.
  bool open_file(const QString& path);
  // Writes the selected complex through a file plugin; false (and an error message) on failure.
  bool save_complex(const QString& path);
  bool save_screenshot(const QString& path);
  // A new point set: `n` points sampled by area (seeded) on the mesh of the
  // selected item, which must have been read from a mesh; false (and an error
  // message) otherwise.
  bool sample_selected_mesh(std::size_t n, std::uint64_t seed);
  // Shows only the marked simplices and boundary facets over a faded scene.
  void show_only_problems(bool only);
  // Centers the view on the marked simplices and boundary facets; false (and a message) when there are none.
  bool frame_problems();

protected:
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

private:
  void create_menus();
  void update_operations();
  void choose_coordinates();

  Scene* scene_;
  Viewer* viewer_;
  Messages_panel* messages_;
  QListView* items_;
  QMenu* operations_;
  QAction* only_problems_ = nullptr;
  std::vector<Plugin_interface*> plugins_;
  std::vector<Io_plugin_interface*> io_plugins_;
};

} // namespace Lab

#endif // MANIFOLD_LAB_MAIN_WINDOW_H
