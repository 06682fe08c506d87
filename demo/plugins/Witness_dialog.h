// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The witness complex plugin's settings and their dialog, which refuses
// settings the algorithm would refuse, with a message in the dialog, before any work.

#ifndef MANIFOLD_LAB_WITNESS_DIALOG_H
#define MANIFOLD_LAB_WITNESS_DIALOG_H

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSpinBox>

#include <cstddef>

namespace Lab {

struct Witness_settings
{
  int k = 2;
  int landmarks = 200;
  QString complex = "weak";
  double relaxation = 0.1;
  double growth = 0.02;
  bool closed = false;  // a hint, as the tool's --closed: the coarse scales are left out without it
};

// The message the settings get refused with for `points` points of R^`dimension`, empty if they are fine.
QString check_witness_settings(const Witness_settings& s, std::size_t dimension, std::size_t points);

class Witness_dialog : public QDialog
{
  Q_OBJECT
public:
  Witness_dialog(const Witness_settings& initial, std::size_t dimension, std::size_t points, QWidget* parent = nullptr);
  Witness_settings settings() const;
  QString message() const { return message_->text(); }
  QSpinBox* k_box() const { return k_; }
  QSpinBox* landmarks_box() const { return landmarks_; }
  QComboBox* complex_box() const { return complex_; }
  QDoubleSpinBox* relaxation_box() const { return relaxation_; }
  void accept() override;

private:
  std::size_t dimension_, points_;
  QSpinBox *k_, *landmarks_;
  QComboBox* complex_;
  QDoubleSpinBox *relaxation_, *growth_;
  QCheckBox* closed_;
  QLabel* message_;
};

} // namespace Lab

#endif // MANIFOLD_LAB_WITNESS_DIALOG_H
