// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The plugins' dialogs refuse what the algorithms would refuse, with a
// message, and stay open; the host refuses an empty or unreadable file with
// the reader's message and adds no item; a complex item draws its marked
// simplices' edges and triangles; the projection of R^D.

#include "Main_window.h"
#include "Projection.h"
#include <Lab/Scene_complex_item.h>
#include "Reconstruction_dialogs.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

class Test_lab_dialogs : public QObject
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
    QVERIFY(!window.open_file(empty));
    QCOMPARE(window.scene().number_of_items(), 0);
    QCOMPARE(window.messages().number_of_errors(), 1);
    QCOMPARE(window.messages().toPlainText(), "error: " + empty + ": the file is empty or holds only comments");
    QVERIFY(!window.open_file(garbage));
    QCOMPARE(window.scene().number_of_items(), 0);
    QCOMPARE(window.messages().number_of_errors(), 2);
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
};

QTEST_MAIN(Test_lab_dialogs)
#include "test_lab.moc"
