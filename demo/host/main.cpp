// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// manifold_reconstruction_lab [--run-plugin tangential|witness] [--screenshot FILE.png]
//                             [--sample-by-area N] [--only-problems] [--frame-problems] [POINT_FILE]
// Without --run-plugin: the interactive lab. With it: loads the file (and
// samples its mesh by area), runs the plugin with its default settings,
// saves the viewer's picture (maybe of the problems only, or framed on them)
// and exits (0, or 1 with the error on standard error).

#include "Main_window.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QTimer>

#include <cstdio>

namespace {

int fail(const QString& message)
{
  std::fprintf(stderr, "manifold_reconstruction_lab: error: %s\n", qPrintable(message));
  return 1;
}

// The plugins beside the executable, or in $MANIFOLD_LAB_PLUGIN_PATH.
QString plugin_directory()
{
  const QByteArray env = qgetenv("MANIFOLD_LAB_PLUGIN_PATH");
  return env.isEmpty() ? QCoreApplication::applicationDirPath() + "/lab_plugins" : QString::fromLocal8Bit(env);
}

} // namespace

int main(int argc, char** argv)
{
  QApplication app(argc, argv);
  QApplication::setApplicationName("manifold_reconstruction_lab");
  QCommandLineParser parser;
  parser.setApplicationDescription("Manifold reconstruction lab: tangential and witness complexes of point clouds.");
  parser.addHelpOption();
  const QCommandLineOption run({"r", "run-plugin"}, "Run the plugin NAME (tangential or witness) with its default settings, then exit.", "NAME");
  const QCommandLineOption shot({"s", "screenshot"}, "Save the viewer's picture to FILE (PNG) before exiting.", "FILE");
  const QCommandLineOption sample("sample-by-area", "Sample the mesh read (an .off or .ply with faces) by area with N points (seed 1), before the plugin.", "N");
  const QCommandLineOption only("only-problems", "Show only the marked simplices and boundary facets, over a faded scene.");
  const QCommandLineOption frame("frame-problems", "Center the view on the marked simplices and boundary facets.");
  parser.addOption(run);
  parser.addOption(shot);
  parser.addOption(sample);
  parser.addOption(only);
  parser.addOption(frame);
  parser.addPositionalArgument("POINT_FILE", "Points to open: .off, nOFF, .ply, .xyz, .pwn, or text/CSV (a mesh: its vertices).");
  parser.process(app);
  const QStringList files = parser.positionalArguments();
  const bool scripted = parser.isSet(run) || parser.isSet(shot) || parser.isSet(sample);
  bool sample_ok = true;
  const long long samples = parser.isSet(sample) ? parser.value(sample).toLongLong(&sample_ok) : 0;
  if(!sample_ok || (parser.isSet(sample) && samples < 1))
    return fail("--sample-by-area needs a number of points, at least 1, got '" + parser.value(sample) + "'");
  if(parser.isSet(sample) && files.isEmpty()) return fail("--sample-by-area needs a mesh file");
  if(files.size() > 1) return fail("give at most one point file, got " + QString::number(files.size()));
  if(parser.isSet(run) && files.isEmpty()) return fail("--run-plugin needs a point file");
  app.setProperty("lab_scripted", scripted);

  // Qt's own widgets crash on a platform without OpenGL (such as "offscreen"): refuse it first.
  QOpenGLContext probe;
  if(!probe.create())
    return fail("no OpenGL on the Qt platform '" + QApplication::platformName() +
                "': give a display, or run under xvfb-run (QT_QPA_PLATFORM=offscreen has no OpenGL here)");

  Lab::Main_window window;
  window.messages().set_echo(scripted);
  const int plugins = window.load_plugins(plugin_directory());
  if(plugins == 0) window.messages().warning("no plugin found in " + plugin_directory());
  window.show();
  if(!scripted) {
    if(!files.isEmpty()) QTimer::singleShot(0, &window, [&] { window.open_file(files[0]); });
    return app.exec();
  }

  // Scripted: each step stops at the first error.
  QApplication::processEvents();
  if(!files.isEmpty() && !window.open_file(files[0])) return 1;
  if(parser.isSet(sample) && !window.sample_selected_mesh(std::size_t(samples), 1)) return 1;
  if(parser.isSet(run)) {
    QAction* action = window.plugin_action(parser.value(run));
    if(!action) return fail("no plugin '" + parser.value(run) + "' (expected tangential or witness) in " + plugin_directory());
    if(!action->isEnabled()) return fail("the " + parser.value(run) + " plugin does not apply to " + files[0]);
    const int errors = window.messages().number_of_errors();
    action->trigger();  // plugins run to completion in scripted runs
    if(window.messages().number_of_errors() > errors) return 1;
  }
  window.viewer().fit_to_scene();
  if(parser.isSet(frame)) window.frame_problems();
  if(parser.isSet(only)) window.show_only_problems(true);
  QApplication::processEvents();
  if(parser.isSet(shot) && !window.save_screenshot(parser.value(shot))) return 1;
  return 0;
}
