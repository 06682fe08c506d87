// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The lab's file plugin: point sets read from OFF, nOFF, PLY, CGAL's .xyz
// and .pwn (with their normals), text/CSV and the package's complex text format, complexes written as OFF or PLY
// (dimension 2 at most) or text (any dimension).

#include <Lab/Io_plugin_interface.h>
#include <Lab/Scene_points_item.h>

#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <write_complex_file.h>

#include <QFileInfo>

#include <algorithm>
#include <QObject>

namespace Lab {

class Point_file_io_plugin : public QObject, public Io_plugin_interface
{
  Q_OBJECT
  Q_INTERFACES(Lab::Io_plugin_interface)
  Q_PLUGIN_METADATA(IID Lab_io_plugin_interface_iid)

public:
  QString name() const override { return "point_file_io_plugin"; }
  QString load_filters() const override { return "Points (*.off *.ply *.xyz *.pwn *.txt *.csv *.pts *.sc);;All files (*)"; }
  QString save_filters() const override { return "OFF (*.off);;PLY (*.ply);;Text, any dimension (*.txt);;Simplicial complex (*.sc)"; }
  bool can_load(const QString&) const override { return true; }  // the reader tells formats apart by content too

  Loaded load(const QString& path, Messages_interface& messages) const override
  {
    namespace SC = CGAL::Simplicial_complex_d;
    SC::IO::Point_file_content content = SC::IO::read_point_file(path.toStdString());
    for(const std::string& w : content.warnings) messages.warning(path + ": " + QString::fromStdString(w));
    Loaded loaded;
    loaded.format = QString::fromStdString(content.format);
    auto points = std::make_shared<SC::Point_cloud_d>(std::move(content.points));
    auto item = std::make_unique<Scene_points_item>(QFileInfo(path).fileName(), points);
    if(!content.normals.empty()) {
      messages.information(QString("%1: %2 points in R^3 with their normals").arg(path).arg(content.normals.size()));
      item->set_normals(std::make_shared<SC::Point_cloud_d>(std::move(content.normals)));
    }
    // A mesh (a face of three vertices at least): its vertices are the points,
    // and the faces are kept to sample it by area (File > Sample the mesh by area...).
    if(std::any_of(content.faces.begin(), content.faces.end(), [](const auto& f) { return f.size() >= 3; }))
      item->set_mesh_faces(std::make_shared<std::vector<std::vector<SC::Vertex_id>>>(std::move(content.faces)));
    loaded.items.push_back(std::move(item));
    return loaded;
  }

  bool can_save(const Scene_item& item) const override { return item.as_complex() != nullptr; }

  void save(const Scene_item& item, const QString& path) const override
  {
    manifold_tools::write_complex_file(path.toStdString(), item.points(), *item.as_complex());
  }
};

} // namespace Lab

#include "Point_file_io_plugin.moc"
