// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The plugins' dialogs refuse what the algorithms would refuse, with a
// message, and stay open; the host refuses an empty or unreadable file with
// the reader's message and adds no item; a complex item draws its marked
// simplices' edges and triangles; the projection of R^D. With the plugins
// loaded for real: a dropped file opens, the tangential plugin's complex is
// saved in every format and read back, a click on the Betti plot shows that
// scale's complex, and the progress dialog's Cancel stops a computation.

#include "Main_window.h"
#include "Projection.h"
#include <Lab/Scene_complex_item.h>
#include <Lab/Scene_points_item.h>
#include "Tangential_dialog.h"
#include "Witness_dialog.h"

#include <Lab/Run_in_worker.h>

#include <CGAL/Simplicial_complex_d/IO/Complex_text_format.h>
#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>

#include <QMimeData>
#include <QProgressDialog>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <fstream>
#include <thread>

class Test_lab : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void tangential_refuses_k_at_least_d()
  {
    Lab::Tangential_dialog dialog(Lab::Tangential_settings(), 3, 100);
    dialog.k_box()->setValue(3);
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Rejected));
    QCOMPARE(dialog.message(), QString("the intrinsic dimension k = 3 must be smaller than the ambient dimension D = 3"));
    dialog.k_box()->setValue(2);
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Accepted));
    QVERIFY(dialog.message().isEmpty());
  }

  void tangential_refuses_bad_sparsification_and_tiny_sets()
  {
    Lab::Tangential_dialog dialog(Lab::Tangential_settings(), 3, 100);
    dialog.sparsify_box()->setText("-1");
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Rejected));
    QCOMPARE(dialog.message(), QString("sparsification: give a positive radius or 'auto', got '-1'"));
    Lab::Tangential_settings s;
    QCOMPARE(Lab::check_tangential_settings(s, 3, 3), QString("a tangential complex of dimension 2 needs at least 4 points, got 3"));
    QCOMPARE(Lab::check_tangential_settings(s, 3, 0), QString("the point set is empty"));
    s.sparsify = "auto";
    QVERIFY(Lab::check_tangential_settings(s, 3, 4).isEmpty());
  }

  void tangential_dialog_keeps_smoothing_and_closed()
  {
    const Lab::Tangential_settings defaults;
    QVERIFY(defaults.smooth);   // noise by default, as the tool
    QVERIFY(!defaults.closed);  // no hole closed unless asked
    Lab::Tangential_settings s;
    s.smooth = false;
    s.closed = true;
    const Lab::Tangential_settings back = Lab::Tangential_dialog(s, 3, 100).settings();
    QCOMPARE(back.smooth, false);
    QCOMPARE(back.closed, true);
    QCOMPARE(Lab::Tangential_dialog(defaults, 3, 100).settings().smooth, true);
  }

  void witness_refuses_bad_settings()
  {
    Lab::Witness_dialog dialog(Lab::Witness_settings(), 3, 100);
    dialog.landmarks_box()->setValue(1);
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Rejected));
    QCOMPARE(dialog.message(), QString("at least 2 landmarks are needed, got 1"));
    dialog.landmarks_box()->setValue(50);
    dialog.complex_box()->setCurrentText("strong");
    dialog.relaxation_box()->setValue(0);
    dialog.accept();
    QCOMPARE(dialog.message(), QString("the strong witness complex needs a relaxation above 0 (without one it has only vertices)"));
    dialog.k_box()->setValue(0);
    dialog.relaxation_box()->setValue(0.1);
    dialog.accept();
    QCOMPARE(dialog.message(), QString("the intrinsic dimension must be at least 1, got 0"));
    dialog.k_box()->setValue(2);
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Accepted));
    QCOMPARE(dialog.settings().complex, QString("strong"));
  }

  void host_refuses_empty_and_garbage_files()
  {
    QTemporaryDir dir;
    const QString empty = dir.filePath("empty.off"), garbage = dir.filePath("garbage.off");
    std::ofstream(empty.toStdString()).flush();
    std::ofstream(garbage.toStdString()) << "OFF\n3 0 0\n1 2 3\n4 five 6\n7 8 9\n";
    Lab::Main_window window;
    QVERIFY(!window.save_complex(dir.filePath("out.off")));  // no file plugin yet
    QVERIFY(window.messages().toPlainText().endsWith("error: save: no file plugin loaded"));
    QVERIFY(!window.open_file(empty));
    QVERIFY(window.messages().toPlainText().endsWith("error: " + empty + ": no file plugin reads it (none loaded from the plugin directory?)"));
    QCOMPARE(window.messages().number_of_errors(), 2);
    QCOMPARE(window.load_plugins(LAB_PLUGIN_DIR), 3);
    QVERIFY(!window.open_file(empty));
    QCOMPARE(window.scene().number_of_items(), 0);
    QCOMPARE(window.messages().number_of_errors(), 3);
    QVERIFY(window.messages().toPlainText().endsWith("\nerror: " + empty + ": the file is empty or holds only comments"));
    QVERIFY(!window.open_file(garbage));
    QCOMPARE(window.scene().number_of_items(), 0);
    QCOMPARE(window.messages().number_of_errors(), 4);
    QVERIFY(!window.save_complex(dir.filePath("out.off")));
    QVERIFY(window.messages().toPlainText().endsWith("error: save: select a complex item first"));
  }

  void complex_item_draws_marked_simplices()
  {
    namespace SC = CGAL::Simplicial_complex_d;
    auto points = std::make_shared<SC::Point_cloud_d>(3);
    for(int i = 0; i < 4; ++i) points->push_back(std::vector<double>{double(i == 1), double(i == 2), double(i == 3)});
    SC::Abstract_simplicial_complex c;
    c.insert({0, 1, 2, 3});
    Lab::Scene_complex_item item("tetrahedron", points, c, {{0, 1, 2}});
    QCOMPARE(item.drawing().edges.size(), std::size_t(2 * 6));
    QCOMPARE(item.drawing().triangles.size(), std::size_t(3 * 4));
    QCOMPARE(item.drawing().marked_edges.size(), std::size_t(2 * 3));
    QCOMPARE(item.drawing().marked_triangles, (std::vector<std::uint32_t>{0, 1, 2}));
    QCOMPARE(item.description(), QString("complex of dimension 3, f-vector 4 6 4 1, 1 marked simplices"));
    QVERIFY(item.drawing().boundary_edges.empty());
    // A triangle's boundary facets: its three edges, drawn apart.
    SC::Abstract_simplicial_complex t;
    t.insert({0, 1, 2});
    Lab::Scene_complex_item triangle("triangle", points, t, {}, {{0, 1}, {1, 2}, {0, 2}});
    QCOMPARE(triangle.drawing().boundary_edges, (std::vector<std::uint32_t>{0, 1, 1, 2, 0, 2}));
    QVERIFY(triangle.drawing().boundary_triangles.empty());
    // Items draw themselves: the complex in its color, then its marked simplices in red.
    const Lab::Projector first_three = [](const double* p, std::size_t) { return QVector3D(float(p[0]), float(p[1]), float(p[2])); };
    const std::vector<Lab::Drawing_batch> batches = item.draw(first_three);
    QCOMPARE(batches.size(), std::size_t(2));
    QCOMPARE(batches[0].triangles.size(), std::size_t(4 * 3 * 3));
    QCOMPARE(batches[0].lines.size(), std::size_t(6 * 2 * 3));
    QCOMPARE(batches[0].points.size(), std::size_t(4 * 3));
    QCOMPARE(batches[0].point_size, 2.f);
    QVERIFY(!batches[0].overlay);
    QCOMPARE(batches[1].color, QColor(220, 30, 30));
    QVERIFY(batches[1].overlay);  // drawn over the surface, not under it
    QCOMPARE(batches[1].triangles.size(), std::size_t(3 * 3));
    QCOMPARE(batches[1].lines.size(), std::size_t(3 * 2 * 3));
    QCOMPARE(triangle.draw(first_three).back().color, QColor(30, 90, 220));  // its boundary, in blue
    const Lab::Scene_points_item all("points", points), landmarks("landmarks", points, {1, 3});
    QVERIFY(all.is_point_set() && !landmarks.is_point_set() && !item.is_point_set());
    QVERIFY(item.as_complex() == &item.complex() && all.as_complex() == nullptr);
    QCOMPARE(all.draw(first_three).front().point_size, 3.f);
    QCOMPARE(landmarks.draw(first_three).front().points, (std::vector<float>{1, 0, 0, 0, 0, 1}));
    QCOMPARE(landmarks.draw(first_three).front().point_size, 7.f);
  }

  void projection_onto_principal_axes()
  {
    // Points of a plane of R^5 spanned by e2 and e4 (variance larger along e2): their first axes.
    CGAL::Simplicial_complex_d::Point_cloud_d points(5);
    for(int i = -2; i <= 2; ++i)
      for(int j = -1; j <= 1; ++j) points.push_back(std::vector<double>{7, 3. * i, 0, double(j), 0});
    Lab::Projection p;
    p.fit(points);
    QCOMPARE(p.description(), QString("3 principal axes of R^5"));
    const double q[5] = {7, 3, 0, 1, 0};
    const QVector3D x = p(q, 5);
    QVERIFY(std::abs(std::abs(x.x()) - 3) < 1e-5 && std::abs(std::abs(x.y()) - 1) < 1e-5 && std::abs(x.z()) < 1e-5);
    p.use_coordinates(5, {4, 1, 0});
    QCOMPARE(p(q, 5), QVector3D(0, 3, 7));
    QCOMPARE(p.description(), QString("coordinates 5 2 1"));
  }

  void dropped_file_opens_and_tangential_complex_saves_in_every_format()
  {
    Lab::Main_window window;
    QCOMPARE(window.load_plugins(LAB_PLUGIN_DIR), 3);  // the file plugin and the two reconstructions
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(MR_SOURCE_DIR "/data/gudhi/tore3D_1307.off")});
    QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    static_cast<QObject&>(window).event(&drop);  // as a drop would, without a drag manager
    QCOMPARE(window.scene().number_of_items(), 1);
    QAction* tangential = window.plugin_action("tangential");
    QVERIFY(tangential && tangential->isEnabled());
    qApp->setProperty("lab_scripted", true);
    tangential->trigger();
    qApp->setProperty("lab_scripted", false);
    QCOMPARE(window.messages().number_of_errors(), 0);
    QCOMPARE(window.scene().number_of_items(), 2);
    QVERIFY(!tangential->isEnabled());  // the complex is selected: not a point set
    QTemporaryDir dir;
    for(const char* extension : {".off", ".ply", ".txt", ".sc"}) {
      const QString path = dir.filePath(QString("torus") + extension);
      QVERIFY(window.save_complex(path));
      namespace IO = CGAL::Simplicial_complex_d::IO;
      const IO::Point_file_content back = std::string(extension) == ".off" || std::string(extension) == ".ply"
                                            ? IO::read_point_file(path.toStdString()) : IO::read_complex_text(path.toStdString());
      QCOMPARE(back.points.size(), std::size_t(1307));
      std::size_t triangles = 0;
      for(const auto& f : back.faces) triangles += f.size() == 3;
      QCOMPARE(triangles, std::size_t(2614));
    }
    QVERIFY(!window.save_complex(dir.filePath("torus.obj")));
    QVERIFY(window.messages().toPlainText().endsWith("error: save: unknown output format '.obj' for " + dir.filePath("torus.obj") +
                                                     ": use .off or .ply (complexes of dimension 2 at most) or .txt (any dimension)"));
  }

  void click_on_the_betti_plot_shows_that_scale()
  {
    Lab::Main_window window;
    window.resize(1000, 800);
    QCOMPARE(window.load_plugins(LAB_PLUGIN_DIR), 3);  // the file plugin and the two reconstructions
    QVERIFY(window.open_file(MR_SOURCE_DIR "/data/gudhi/sphere3D_2646.off"));
    qApp->setProperty("lab_scripted", true);
    window.plugin_action("witness")->trigger();
    qApp->setProperty("lab_scripted", false);
    QCOMPARE(window.messages().number_of_errors(), 0);
    // By name: the plugin has its own copy of the widget's class (no qobject_cast across it).
    auto* plot = window.findChild<QWidget*>("betti_plot");
    QVERIFY2(plot, qPrintable(window.messages().toPlainText()));
    // Items: the hidden points, the plateau's landmarks and complex (hidden),
    // and the surface at the plateau's landmarks.
    QCOMPARE(window.scene().number_of_items(), 4);
    QVERIFY(window.scene().item(2)->name().endsWith("landmarks (plateau)"));
    QVERIFY(!window.scene().item(2)->visible());
    QCOMPARE(window.scene().item(3)->name(), QString("surface of sphere3D_2646.off at the plateau's 200 landmarks"));
    QVERIFY(window.scene().item(3)->visible());
    plot->resize(600, 200);
    QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, QPoint(42, 100));  // the left end: the first step
    QCOMPARE(window.scene().number_of_items(), 4);  // in place of the plateau's; the surface hidden
    QVERIFY(!window.scene().item(1)->visible());
    QCOMPARE(window.scene().item(3)->name(), QString("witness complex of sphere3D_2646.off, 1 landmarks"));
    QCOMPARE(window.scene().item(2)->name(), QString("landmarks of sphere3D_2646.off (1)"));
    QVERIFY2(window.messages().toPlainText().endsWith("witness complex of sphere3D_2646.off, 1 landmarks: radius inf, Z/2 Betti numbers 1 0 0 "
                                                      "(dimensions 0 to 2; its 0 simplices of dimension 3 fill 2-cycles)"),
             qPrintable(window.messages().toPlainText()));
  }

  void cancel_stops_the_computation()
  {
    QWidget parent;
    QTimer::singleShot(700, [] {
      for(QWidget* w : QApplication::topLevelWidgets())
        if(auto* d = qobject_cast<QProgressDialog*>(w))
          if(auto* button = d->findChild<QPushButton*>()) button->click();
    });
    int calls = 0;
    const QString error = Lab::run_in_worker(&parent, "test", [&](const CGAL::Simplicial_complex_d::Progress_callback& callback) {
      for(std::size_t i = 0;; ++i) {
        ++calls;
        if(!callback({"counting", i % 1000, 1000})) throw CGAL::Simplicial_complex_d::Cancelled("counting");
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
    QCOMPARE(error, QString("cancelled"));
    QVERIFY(calls > 10);
    qApp->setProperty("lab_scripted", true);
    QCOMPARE(Lab::run_in_worker(&parent, "test", [](const CGAL::Simplicial_complex_d::Progress_callback&) { throw 1; }),
             QString("unknown error (an exception that is not a std::exception)"));
    QCOMPARE(Lab::run_in_worker(&parent, "test", [](const CGAL::Simplicial_complex_d::Progress_callback&) {
               throw std::invalid_argument("bad input");
             }), QString("bad input"));
    qApp->setProperty("lab_scripted", false);
  }
};

QTEST_MAIN(Test_lab)
#include "test_lab.moc"
