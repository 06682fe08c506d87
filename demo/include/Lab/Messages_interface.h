// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The messages panel as plugins see it (the shape of CGAL Lab's Messages_interface).

#ifndef MANIFOLD_LAB_MESSAGES_INTERFACE_H
#define MANIFOLD_LAB_MESSAGES_INTERFACE_H

#include <QString>

namespace Lab {

class Messages_interface
{
public:
  virtual ~Messages_interface() = default;
  virtual void information(const QString& text) = 0;
  virtual void warning(const QString& text) = 0;
  virtual void error(const QString& text) = 0;
};

} // namespace Lab

#endif // MANIFOLD_LAB_MESSAGES_INTERFACE_H
