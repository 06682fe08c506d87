// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "Main_window.h"



#include <QColorDialog>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QInputDialog>
#include <QMenuBar>
#include <QMimeData>
#include <QPluginLoader>

#include <Lab/Scene_points_item.h>

#include <CGAL/Simplicial_complex_d/Mesh_sampling.h>

#include <algorithm>
#include <memory>

namespace Lab {

Main_window::Main_window()
  : scene_(new Scene(this)), viewer_(new Viewer(scene_, this)), messages_(new Messages_panel(this)), items_(new QListView(this))
{
  setWindowTitle("Manifold reconstruction lab");
  setCentralWidget(viewer_);
  setAcceptDrops(true);
  items_->setModel(scene_);
  auto* items_dock = new QDockWidget("Items", this);
  items_dock->setWidget(items_);
  addDockWidget(Qt::LeftDockWidgetArea, items_dock);
  auto* messages_dock = new QDockWidget("Messages", this);
  messages_dock->setWidget(messages_);
  addDockWidget(Qt::BottomDockWidgetArea, messages_dock);
  connect(items_->selectionModel(), &QItemSelectionModel::currentChanged, this,
          [this](const QModelIndex& i) { if(i.row() != scene_->main_selection_index()) scene_->set_selected_item(i.row()); });
  connect(scene_, &Scene::selection_changed, this, [this](int id) {
    items_->setCurrentIndex(scene_->index(id));
    update_operations();
  });
  connect(items_, &QListView::doubleClicked, this, [this](const QModelIndex& i) {
    Scene_item* it = scene_->item(i.row());
    const QColor c = it ? QColorDialog::getColor(it->color(), this, "Color of " + it->name()) : QColor();
    if(c.isValid()) { it->set_color(c); scene_->item_changed(i.row()); }
  });
  create_menus();
  resize(1100, 750);
}

Main_window::~Main_window()
{
  for(Plugin_interface* p : plugins_) p->closure();
}

void Main_window::create_menus()
{
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&Open points...", QKeySequence::Open, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open points", QString(), io_plugins_.empty() ? "All files (*)" : io_plugins_.front()->load_filters());
    if(!path.isEmpty()) open_file(path);
  });
  file->addAction("Sample the &mesh by area...", this, [this] {
    bool ok = false;
    const int n = QInputDialog::getInt(this, "Sample the mesh by area", "Points (seed 1):", 10000, 10, 10000000, 1000, &ok);
    if(ok) sample_selected_mesh(std::size_t(n), 1);
  });
  file->addAction("&Save complex as...", QKeySequence::Save, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Save complex", QString(), io_plugins_.empty() ? "All files (*)" : io_plugins_.front()->save_filters());
    if(!path.isEmpty()) save_complex(path);
  });
  file->addAction("Save s&creenshot...", this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Save screenshot", "screenshot.png", "PNG (*.png)");
    if(!path.isEmpty()) save_screenshot(path);
  });
  file->addSeparator();
  file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);
  QMenu* view = menuBar()->addMenu("&View");
  view->addAction("&Fit to scene", QKeySequence(Qt::Key_F), viewer_, &Viewer::fit_to_scene);
  view->addAction("Project onto &principal axes", this, [this] {
    const Scene_item* it = scene_->item(scene_->main_selection_index());
    if(!it) return;
    viewer_->projection().fit(it->points());
    viewer_->rebuild();
    messages_->information("projection: " + viewer_->projection().description());
  });
  view->addAction("Project onto &coordinates...", this, &Main_window::choose_coordinates);
  view->addSeparator();
  only_problems_ = view->addAction("Show only the &problems", QKeySequence(Qt::Key_P), this,
                                   [this](bool only) { show_only_problems(only); });
  only_problems_->setCheckable(true);
  view->addAction("Frame the p&roblems", QKeySequence(Qt::Key_R), this, [this] { frame_problems(); });
  operations_ = menuBar()->addMenu("&Operations");
}

void Main_window::choose_coordinates()
{
  const Scene_item* it = scene_->item(scene_->main_selection_index());
  if(!it) return;
  const std::size_t D = it->points().dimension();
  const QString text = QInputDialog::getText(this, "Projection", QString("Three coordinates among 1 to %1:").arg(D),
                                             QLineEdit::Normal, "1 2 3");
  const QStringList parts = text.split(' ', Qt::SkipEmptyParts);
  std::array<std::size_t, 3> c{};
  bool ok = parts.size() == 3;
  for(int a = 0; ok && a < 3; ++a) {
    const int v = parts[a].toInt(&ok);
    ok = ok && v >= 1 && std::size_t(v) <= D;
    c[std::size_t(a)] = std::size_t(v - 1);
  }
  if(!ok) {
    if(!text.isEmpty()) messages_->error(QString("projection: give three coordinates among 1 to %1, got '%2'").arg(D).arg(text));
    return;
  }
  viewer_->projection().use_coordinates(D, c);
  viewer_->rebuild();
  messages_->information("projection: " + viewer_->projection().description());
}

int Main_window::load_plugins(const QString& directory)
{
  int loaded = 0;
  const QDir dir(directory);
  for(const QString& name : dir.entryList(QDir::Files)) {
    QPluginLoader loader(dir.absoluteFilePath(name));
    QObject* object = loader.instance();
    if(auto* io = object ? qobject_cast<Io_plugin_interface*>(object) : nullptr) {
      io_plugins_.push_back(io);
      ++loaded;
      continue;
    }
    auto* plugin = object ? qobject_cast<Plugin_interface*>(object) : nullptr;
    if(!plugin) {
      if(QLibrary::isLibrary(name)) messages_->warning("not a lab plugin: " + name + " (" + loader.errorString() + ")");
      continue;
    }
    plugin->init(this, scene_, messages_);
    for(QAction* a : plugin->actions()) operations_->addAction(a);
    plugins_.push_back(plugin);
    ++loaded;
  }
  update_operations();
  return loaded;
}

QAction* Main_window::plugin_action(const QString& name) const
{
  for(Plugin_interface* p : plugins_)
    for(QAction* a : p->actions())
      if(a->property("lab_name").toString() == name) return a;
  return nullptr;
}

void Main_window::update_operations()
{
  for(Plugin_interface* p : plugins_)
    for(QAction* a : p->actions()) a->setEnabled(p->applicable(a));
}

bool Main_window::open_file(const QString& path)
{
  const auto io = std::find_if(io_plugins_.begin(), io_plugins_.end(), [&](Io_plugin_interface* p) { return p->can_load(path); });
  if(io == io_plugins_.end()) {
    messages_->error(path + ": no file plugin reads it (none loaded from the plugin directory?)");
    return false;
  }
  try {
    Io_plugin_interface::Loaded loaded = (*io)->load(path, *messages_);
    for(std::unique_ptr<Scene_item>& item : loaded.items) {
      const auto& points = item->points();
      if(scene_->number_of_items() == 0 || viewer_->projection().dimension() != points.dimension())
        viewer_->projection().fit(points);
      const QString summary = QString("%1: %2 points in R^%3 (%4), shown on %5")
                                .arg(path).arg(points.size()).arg(points.dimension()).arg(loaded.format)
                                .arg(viewer_->projection().description());
      scene_->add_item(item.release());
      messages_->information(summary);
    }
    viewer_->fit_to_scene();
    return true;
  } catch(const std::exception& e) {
    const QString what = e.what();  // the reader's messages start with the path
    messages_->error(what.startsWith(path) ? what : path + ": " + what);
    return false;
  }
}

bool Main_window::save_complex(const QString& path)
{
  const Scene_item* it = scene_->item(scene_->main_selection_index());
  const auto io = std::find_if(io_plugins_.begin(), io_plugins_.end(), [&](Io_plugin_interface* p) { return it && p->can_save(*it); });
  if(io == io_plugins_.end()) {
    messages_->error(io_plugins_.empty() ? "save: no file plugin loaded" : "save: select a complex item first");
    return false;
  }
  try {
    (*io)->save(*it, path);
    messages_->information("wrote " + path);
    return true;
  } catch(const std::exception& e) {
    messages_->error("save: " + QString(e.what()));
    return false;
  }
}

bool Main_window::sample_selected_mesh(std::size_t n, std::uint64_t seed)
{
  const int index = scene_->main_selection_index();
  Scene_item* it = scene_->item(index);
  if(!it || !it->mesh_faces()) {
    messages_->error("sample by area: select a point set read from a mesh (a file with faces)");
    return false;
  }
  try {
    auto points = std::make_shared<CGAL::Simplicial_complex_d::Point_cloud_d>(
      CGAL::Simplicial_complex_d::sample_by_area(it->points(), *it->mesh_faces(), n, seed));
    const QString name = QString("%1 sampled by area (%2 points, seed %3)").arg(it->name()).arg(n).arg(seed);
    messages_->information(name + QString(": on the %1 faces of the mesh").arg(it->mesh_faces()->size()));
    it->set_visible(false);  // the sample shows the mesh
    scene_->item_changed(index);
    scene_->add_item(new Scene_points_item(name, points));
    viewer_->fit_to_scene();
    return true;
  } catch(const std::exception& e) {
    messages_->error("sample by area: " + QString(e.what()));
    return false;
  }
}

void Main_window::show_only_problems(bool only)
{
  if(only_problems_ && only_problems_->isChecked() != only) only_problems_->setChecked(only);
  viewer_->show_only_problems(only);
}

bool Main_window::frame_problems()
{
  if(viewer_->frame_problems()) return true;
  messages_->information("frame the problems: no marked simplex or boundary facet is shown");
  viewer_->fit_to_scene();
  return false;
}

bool Main_window::save_screenshot(const QString& path)
{
  if(viewer_->grabFramebuffer().save(path)) {
    messages_->information("screenshot written to " + path);
    return true;
  }
  messages_->error("screenshot: cannot write " + path);
  return false;
}

void Main_window::dragEnterEvent(QDragEnterEvent* e)
{
  if(e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void Main_window::dropEvent(QDropEvent* e)
{
  for(const QUrl& url : e->mimeData()->urls())
    if(url.isLocalFile()) open_file(url.toLocalFile());
}

} // namespace Lab
