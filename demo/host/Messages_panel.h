// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The messages panel; in scripted runs it also prints each message on
// standard output (errors on standard error) and counts the errors.

#ifndef MANIFOLD_LAB_MESSAGES_PANEL_H
#define MANIFOLD_LAB_MESSAGES_PANEL_H

#include <Lab/Messages_interface.h>

#include <QPlainTextEdit>

namespace Lab {

class Messages_panel : public QPlainTextEdit, public Messages_interface
{
  Q_OBJECT
public:
  explicit Messages_panel(QWidget* parent = nullptr);
  void set_echo(bool echo) { echo_ = echo; }
  int number_of_errors() const { return errors_; }

  void information(const QString& text) override { add("", text); }
  void warning(const QString& text) override { add("warning: ", text); }
  void error(const QString& text) override;

private:
  void add(const QString& prefix, const QString& text);
  bool echo_ = false;
  int errors_ = 0;
};

} // namespace Lab

#endif // MANIFOLD_LAB_MESSAGES_PANEL_H
