// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "Witness_dialog.h"
#include "Dialog_parts.h"

#include <QFormLayout>
#include <QVBoxLayout>

namespace Lab {

QString check_witness_settings(const Witness_settings& s, std::size_t dimension, std::size_t points)
{
  if(points == 0) return "the point set is empty";
  if(dimension == 0) return "the points have no coordinates";
  if(s.k < 1) return QString("the intrinsic dimension must be at least 1, got %1").arg(s.k);
  if(s.k > 27) return QString("the multi-scale reconstruction goes up to intrinsic dimension 27, got %1").arg(s.k);
  if(s.landmarks < 2) return QString("at least 2 landmarks are needed, got %1").arg(s.landmarks);
  if(s.complex != "weak" && s.complex != "strong" && s.complex != "lazy") return "unknown complex '" + s.complex + "'";
  if(!(s.relaxation >= 0)) return "the relaxation must be at least 0";
  if(s.complex == "strong" && !(s.relaxation > 0)) return "the strong witness complex needs a relaxation above 0 (without one it has only vertices)";
  if(!(s.growth >= 0)) return "the growth must be at least 0";
  return {};
}

Witness_dialog::Witness_dialog(const Witness_settings& initial, std::size_t dimension, std::size_t points, QWidget* parent)
  : QDialog(parent), dimension_(dimension), points_(points), k_(new QSpinBox(this)), landmarks_(new QSpinBox(this)),
    complex_(new QComboBox(this)), relaxation_(new QDoubleSpinBox(this)), growth_(new QDoubleSpinBox(this)),
    closed_(new QCheckBox("closed manifold (plateau with Poincare duality)", this)), message_(message_label(this))
{
  setWindowTitle("Witness complex");
  k_->setRange(0, 64);
  k_->setValue(initial.k);
  landmarks_->setRange(0, 1000000);
  landmarks_->setValue(initial.landmarks);
  complex_->addItems({"weak", "strong", "lazy"});
  complex_->setCurrentText(initial.complex);
  relaxation_->setDecimals(3);
  relaxation_->setRange(0, 10);
  relaxation_->setSingleStep(0.05);
  relaxation_->setValue(initial.relaxation);
  growth_->setDecimals(3);
  growth_->setRange(0, 1);
  growth_->setSingleStep(0.01);
  growth_->setValue(initial.growth);
  closed_->setChecked(initial.closed);
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  form->addRow("Intrinsic dimension k", k_);
  form->addRow(QString("Landmarks at most (of %1 points)").arg(points), landmarks_);
  form->addRow("Complex", complex_);
  form->addRow("Relaxation (fraction of the scale)", relaxation_);
  form->addRow("Betti numbers at each growth of", growth_);
  form->addRow(closed_);
  layout->addLayout(form);
  layout->addWidget(message_);
  add_buttons(this, layout);
}

Witness_settings Witness_dialog::settings() const
{
  return {k_->value(), landmarks_->value(), complex_->currentText(), relaxation_->value(), growth_->value(), closed_->isChecked()};
}

void Witness_dialog::accept()
{
  const QString error = check_witness_settings(settings(), dimension_, points_);
  message_->setText(error);
  if(error.isEmpty()) QDialog::accept();
}

} // namespace Lab
