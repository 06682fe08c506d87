// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a file plugin of the lab implements, as CGAL Lab's IO plugins
// (CGAL_Lab_io_plugin_interface.h): which files it reads into items, which
// items it writes; the host reads and writes no file itself.

#ifndef MANIFOLD_LAB_IO_PLUGIN_INTERFACE_H
#define MANIFOLD_LAB_IO_PLUGIN_INTERFACE_H

#include <Lab/Messages_interface.h>
#include <Lab/Scene_item.h>

#include <QString>
#include <QtPlugin>

#include <memory>
#include <vector>

namespace Lab {

class Io_plugin_interface
{
public:
  // What a file gave: its items, and the name of its format for the host's message.
  struct Loaded
  {
    std::vector<std::unique_ptr<Scene_item>> items;
    QString format;
  };

  virtual ~Io_plugin_interface() = default;
  virtual QString name() const = 0;
  // The file dialogs' filters, such as "Point sets (*.off *.ply)".
  virtual QString load_filters() const = 0;
  virtual QString save_filters() const = 0;
  virtual bool can_load(const QString& path) const = 0;
  // Reads `path`; its warnings go to `messages`. Throws std::exception, with a message, on failure.
  virtual Loaded load(const QString& path, Messages_interface& messages) const = 0;
  virtual bool can_save(const Scene_item& item) const = 0;
  // Writes `item` to `path`, in the format its extension names. Throws std::exception on failure.
  virtual void save(const Scene_item& item, const QString& path) const = 0;
};

} // namespace Lab

#define Lab_io_plugin_interface_iid "org.manifold-reconstruction.Lab.IOPluginInterface/1.0"
Q_DECLARE_INTERFACE(Lab::Io_plugin_interface, Lab_io_plugin_interface_iid)

#endif // MANIFOLD_LAB_IO_PLUGIN_INTERFACE_H
