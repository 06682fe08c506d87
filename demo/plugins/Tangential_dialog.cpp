// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "Tangential_dialog.h"
#include "Dialog_parts.h"

#include <QFormLayout>
#include <QVBoxLayout>

#include <cmath>

namespace Lab {

QString check_tangential_settings(const Tangential_settings& s, std::size_t dimension, std::size_t points)
{
  if(points == 0) return "the point set is empty";
  if(s.k < 1) return QString("the intrinsic dimension must be at least 1, got %1").arg(s.k);
  if(std::size_t(s.k) >= dimension)
    return QString("the intrinsic dimension k = %1 must be smaller than the ambient dimension D = %2").arg(s.k).arg(dimension);
  if(points < std::size_t(s.k) + 2)
    return QString("a tangential complex of dimension %1 needs at least %2 points, got %3").arg(s.k).arg(s.k + 2).arg(points);
  if(s.neighbors != 0 && s.neighbors < s.k) return QString("at least k = %1 neighbors are needed for the tangent spaces").arg(s.k);
  if(!s.sparsify.isEmpty() && s.sparsify != "auto") {
    bool ok = false;
    const double r = s.sparsify.toDouble(&ok);
    if(!ok || !(r > 0) || !std::isfinite(r)) return "sparsification: give a positive radius or 'auto', got '" + s.sparsify + "'";
  }
  if(!(s.time_limit >= 0)) return "the time limit must be at least 0 seconds";
  return {};
}

Tangential_dialog::Tangential_dialog(const Tangential_settings& initial, std::size_t dimension, std::size_t points, QWidget* parent)
  : QDialog(parent), dimension_(dimension), points_(points), k_(new QSpinBox(this)), neighbors_(new QSpinBox(this)),
    strategy_(new QComboBox(this)), sparsify_(new QLineEdit(initial.sparsify, this)), time_limit_(new QDoubleSpinBox(this)),
    smooth_(new QCheckBox("denoise when the sample looks noisy (kept only if it removes most inconsistencies)", this)),
    closed_(new QCheckBox("closed manifold: the repair may close holes (the sample's boundary too)", this)),
    message_(message_label(this))
{
  setWindowTitle("Tangential complex");
  k_->setRange(0, 64);
  k_->setValue(initial.k);
  neighbors_->setRange(0, 10000);
  neighbors_->setSpecialValueText("default");
  neighbors_->setValue(initial.neighbors);
  strategy_->addItems({"automatic", "skyline-weights", "perturb-weights", "perturb-positions"});
  strategy_->setCurrentText(initial.strategy);
  sparsify_->setPlaceholderText("none, 'auto' or a radius");
  time_limit_->setRange(0, 3600);
  time_limit_->setValue(initial.time_limit);
  smooth_->setChecked(initial.smooth);
  closed_->setChecked(initial.closed);
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  form->addRow(QString("Intrinsic dimension k (D = %1)").arg(dimension), k_);
  form->addRow("Neighbors for the tangent spaces", neighbors_);
  form->addRow("Inconsistency removal", strategy_);
  form->addRow("Sparsification radius", sparsify_);
  form->addRow("Time limit of the removal (s)", time_limit_);
  form->addRow(smooth_);
  form->addRow(closed_);
  layout->addLayout(form);
  layout->addWidget(message_);
  add_buttons(this, layout);
}

Tangential_settings Tangential_dialog::settings() const
{
  return {k_->value(),       neighbors_->value(),     strategy_->currentText(), sparsify_->text().trimmed(),
          time_limit_->value(), smooth_->isChecked(), closed_->isChecked()};
}

void Tangential_dialog::accept()
{
  const QString error = check_tangential_settings(settings(), dimension_, points_);
  message_->setText(error);
  if(error.isEmpty()) QDialog::accept();
}

} // namespace Lab
