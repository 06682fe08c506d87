// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs a long computation in a worker thread while the interface stays
// live: a progress dialog follows the library's progress callback, and its
// Cancel button makes the callback return false. Scripted runs (the host's
// --run-plugin) show no dialog. Returns the error message, empty on success.

#ifndef MANIFOLD_LAB_RUN_IN_WORKER_H
#define MANIFOLD_LAB_RUN_IN_WORKER_H

#include <CGAL/Simplicial_complex_d/Progress.h>

#include <QApplication>
#include <QEventLoop>
#include <QProgressDialog>
#include <QThread>
#include <QTimer>

#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace Lab {

// Whether the host runs a plugin from the command line (no dialogs: default settings).
inline bool scripted_run() { return qApp && qApp->property("lab_scripted").toBool(); }

inline QString run_in_worker(QWidget* parent, const QString& title,
                             const std::function<void(const CGAL::Simplicial_complex_d::Progress_callback&)>& job)
{
  struct Shared
  {
    std::mutex mutex;
    std::string phase;
    double fraction = 0;
    std::atomic<bool> cancel{false};
    QString error;
  };
  auto shared = std::make_shared<Shared>();
  CGAL::Simplicial_complex_d::Progress_callback callback = [shared](const CGAL::Simplicial_complex_d::Progress& p) {
    std::lock_guard<std::mutex> lock(shared->mutex);
    shared->phase = p.phase;
    shared->fraction = p.fraction();
    return !shared->cancel.load();
  };
  QThread* thread = QThread::create([=] {
    try {
      job(callback);
    } catch(const CGAL::Simplicial_complex_d::Cancelled&) {
      shared->error = "cancelled";
    } catch(const std::exception& e) {
      shared->error = e.what();
    } catch(...) {
      shared->error = "unknown error (an exception that is not a std::exception)";
    }
  });
  std::unique_ptr<QProgressDialog> dialog;
  if(!scripted_run()) {
    dialog = std::make_unique<QProgressDialog>(title, "Cancel", 0, 1000, parent);
    dialog->setWindowModality(Qt::WindowModal);
    dialog->setMinimumDuration(300);
    QObject::connect(dialog.get(), &QProgressDialog::canceled, [shared] { shared->cancel = true; });
  }
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&] {
    if(!dialog) return;
    if(dialog->wasCanceled()) shared->cancel = true;  // closed by Escape, say, not by its button
    std::lock_guard<std::mutex> lock(shared->mutex);
    dialog->setLabelText(title + " (" + QString::fromStdString(shared->phase) + ")");
    dialog->setValue(int(shared->fraction * 999));
  });
  QEventLoop loop;
  QObject::connect(thread, &QThread::finished, &loop, &QEventLoop::quit);
  timer.start(100);
  thread->start();
  loop.exec();
  thread->wait();
  delete thread;
  return shared->error;
}

} // namespace Lab

#endif // MANIFOLD_LAB_RUN_IN_WORKER_H
