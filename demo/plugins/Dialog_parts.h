// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the plugins' dialogs share: the red message line and the OK and Cancel buttons.

#ifndef MANIFOLD_LAB_DIALOG_PARTS_H
#define MANIFOLD_LAB_DIALOG_PARTS_H

#include <QDialog>
#include <QDialogButtonBox>
#include <QLabel>
#include <QVBoxLayout>

namespace Lab {

inline QLabel* message_label(QWidget* parent)
{
  auto* label = new QLabel(parent);
  label->setStyleSheet("color: #b00000");
  label->setWordWrap(true);
  return label;
}

inline void add_buttons(QDialog* dialog, QVBoxLayout* layout)
{
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, dialog);
  QObject::connect(buttons, &QDialogButtonBox::accepted, dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
  layout->addWidget(buttons);
}

} // namespace Lab

#endif // MANIFOLD_LAB_DIALOG_PARTS_H
