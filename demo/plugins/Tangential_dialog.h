// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tangential complex plugin's settings and their dialog, which refuses
// settings the algorithm would refuse, with a message in the dialog, before any work.

#ifndef MANIFOLD_LAB_TANGENTIAL_DIALOG_H
#define MANIFOLD_LAB_TANGENTIAL_DIALOG_H

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include <cstddef>

namespace Lab {

struct Tangential_settings
{
  int k = 2;
  int neighbors = 0;  // for the tangent spaces' PCA; 0: the library's default
  QString strategy = "automatic";
  QString sparsify;   // empty, "auto" or a radius
  double time_limit = 30;
  bool smooth = true;   // denoise when the sample looks noisy and that helps (smooth_if_noisy())
  bool closed = false;  // the manifold has no boundary: the repair may close holes
};

// The message the settings get refused with for `points` points of R^`dimension`, empty if they are fine.
QString check_tangential_settings(const Tangential_settings& s, std::size_t dimension, std::size_t points);

class Tangential_dialog : public QDialog
{
  Q_OBJECT
public:
  Tangential_dialog(const Tangential_settings& initial, std::size_t dimension, std::size_t points, QWidget* parent = nullptr);
  Tangential_settings settings() const;
  QString message() const { return message_->text(); }
  QSpinBox* k_box() const { return k_; }
  QLineEdit* sparsify_box() const { return sparsify_; }
  void accept() override;

private:
  std::size_t dimension_, points_;
  QSpinBox *k_, *neighbors_;
  QComboBox* strategy_;
  QLineEdit* sparsify_;
  QDoubleSpinBox* time_limit_;
  QCheckBox *smooth_, *closed_;
  QLabel* message_;
};

} // namespace Lab

#endif // MANIFOLD_LAB_TANGENTIAL_DIALOG_H
