// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Betti diagram of a multi-scale run: the Z/2 Betti numbers of each
// recorded step against 1/radius (log scale), the plateau shaded (yellow),
// the runner-up (blue) and the coarse steps (grey), the step shown marked;
// a click picks the nearest step.

#ifndef MANIFOLD_LAB_BETTI_PLOT_WIDGET_H
#define MANIFOLD_LAB_BETTI_PLOT_WIDGET_H

#include <QWidget>

#include <cstddef>
#include <vector>

namespace Lab {

struct Betti_plot_step
{
  std::size_t landmarks = 0;
  double radius = 0;
  std::vector<std::size_t> betti;
  bool coarse = false;  // on no plateau (its complex nearly a cone)
};

class Betti_plot_widget : public QWidget
{
  Q_OBJECT
public:
  explicit Betti_plot_widget(QWidget* parent = nullptr);
  void set_steps(std::vector<Betti_plot_step> steps, std::size_t plateau_first, std::size_t plateau_last);
  // Shades the runner-up plateau too (until the next `set_steps()`).
  void set_runner_up(std::size_t first, std::size_t last) { runner_first_ = first; runner_last_ = last; has_runner_up_ = true; update(); }
  void set_shown_step(std::size_t step) { shown_ = step; update(); }
  // The step nearest to horizontal position `x`, or -1.
  int step_at(int x) const;
  QSize sizeHint() const override { return {520, 220}; }

Q_SIGNALS:
  void step_clicked(int step);

protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;

private:
  double x_of(std::size_t step) const;
  QRectF plot_area() const;

  std::vector<Betti_plot_step> steps_;
  std::size_t first_ = 0, last_ = 0, shown_ = 0, runner_first_ = 0, runner_last_ = 0;
  bool has_runner_up_ = false;
  double lo_ = 0, hi_ = 1;  // log(1/radius) range of the finite steps
};

} // namespace Lab

#endif // MANIFOLD_LAB_BETTI_PLOT_WIDGET_H
