// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "Betti_plot_widget.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace Lab {

namespace {
const QColor betti_colors[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44), QColor(148, 103, 189),
                               QColor(255, 127, 14), QColor(140, 86, 75)};
}

Betti_plot_widget::Betti_plot_widget(QWidget* parent) : QWidget(parent) { setMinimumSize(300, 160); }

void Betti_plot_widget::set_steps(std::vector<Betti_plot_step> steps, std::size_t plateau_first, std::size_t plateau_last)
{
  steps_ = std::move(steps);
  first_ = plateau_first;
  last_ = plateau_last;
  has_runner_up_ = false;
  shown_ = plateau_last;
  lo_ = std::numeric_limits<double>::infinity();
  hi_ = -lo_;
  for(const Betti_plot_step& s : steps_)
    if(std::isfinite(s.radius) && s.radius > 0) {
      lo_ = std::min(lo_, -std::log(s.radius));
      hi_ = std::max(hi_, -std::log(s.radius));
    }
  if(!(hi_ > lo_)) { lo_ = 0; hi_ = 1; }
  update();
}

QRectF Betti_plot_widget::plot_area() const { return QRectF(40, 10, width() - 50, height() - 40); }

double Betti_plot_widget::x_of(std::size_t step) const
{
  const QRectF a = plot_area();
  const double r = steps_[step].radius;
  const double t = std::isfinite(r) && r > 0 ? (-std::log(r) - lo_) / (hi_ - lo_) : 0.;  // the first step, at infinity: left
  return a.left() + t * a.width();
}

int Betti_plot_widget::step_at(int x) const
{
  int best = -1;
  double distance = 1e300;
  for(std::size_t i = 0; i < steps_.size(); ++i)
    if(std::abs(x_of(i) - x) < distance) { distance = std::abs(x_of(i) - x); best = int(i); }
  return best;
}

void Betti_plot_widget::paintEvent(QPaintEvent*)
{
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  const QRectF a = plot_area();
  p.setPen(Qt::black);
  p.drawRect(a);
  p.drawText(QRectF(a.left(), a.bottom() + 4, a.width(), 20), Qt::AlignCenter, "1 / radius (log scale): plateau yellow, runner-up blue, coarse grey; click a scale to show it");
  if(steps_.empty()) return;
  std::size_t top = 1;
  for(const Betti_plot_step& s : steps_)
    for(std::size_t b : s.betti) top = std::max(top, b);
  auto y_of = [&](std::size_t b) { return a.bottom() - double(b) / double(top) * (a.height() - 8); };
  p.drawText(QRectF(0, a.top() - 6, 36, 14), Qt::AlignRight, QString::number(top));
  p.drawText(QRectF(0, a.bottom() - 8, 36, 14), Qt::AlignRight, "0");
  for(std::size_t i = 0; i + 1 < steps_.size(); ++i)
    if(steps_[i].coarse) p.fillRect(QRectF(QPointF(x_of(i), a.top()), QPointF(x_of(i + 1), a.bottom())), QColor(232, 232, 232));
  if(has_runner_up_)
    p.fillRect(QRectF(QPointF(x_of(runner_first_), a.top()), QPointF(x_of(runner_last_), a.bottom())), QColor(200, 222, 255));
  p.fillRect(QRectF(QPointF(x_of(first_), a.top()), QPointF(x_of(last_), a.bottom())), QColor(255, 230, 150));
  const std::size_t dimensions = steps_.back().betti.size();
  for(std::size_t d = 0; d < dimensions; ++d) {
    QPainterPath path;
    for(std::size_t i = 0; i < steps_.size(); ++i) {
      const double y = y_of(d < steps_[i].betti.size() ? steps_[i].betti[d] : 0);
      if(i == 0) path.moveTo(x_of(i), y);
      else { path.lineTo(x_of(i), path.currentPosition().y()); path.lineTo(x_of(i), y); }  // a staircase
    }
    p.setPen(QPen(betti_colors[d % 6], 2));
    p.drawPath(path);
    p.drawText(QPointF(a.left() + 6 + 40 * double(d), a.top() + 14), QString("b%1").arg(d));
  }
  if(shown_ < steps_.size()) {
    p.setPen(QPen(Qt::black, 1, Qt::DashLine));
    p.drawLine(QPointF(x_of(shown_), a.top()), QPointF(x_of(shown_), a.bottom()));
  }
}

void Betti_plot_widget::mousePressEvent(QMouseEvent* e)
{
  const int step = step_at(int(e->position().x()));
  if(step >= 0) Q_EMIT step_clicked(step);
}

} // namespace Lab
