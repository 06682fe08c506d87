// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "Messages_panel.h"

#include <cstdio>

namespace Lab {

Messages_panel::Messages_panel(QWidget* parent) : QPlainTextEdit(parent)
{
  setReadOnly(true);
  setMaximumBlockCount(10000);
}

void Messages_panel::error(const QString& text)
{
  ++errors_;
  add("error: ", text);
}

void Messages_panel::add(const QString& prefix, const QString& text)
{
  appendPlainText(prefix + text);
  if(!echo_) return;
  std::FILE* out = prefix == "error: " ? stderr : stdout;
  std::fprintf(out, "manifold_reconstruction_lab: %s%s\n", qPrintable(prefix), qPrintable(text));
  std::fflush(out);
}

} // namespace Lab
