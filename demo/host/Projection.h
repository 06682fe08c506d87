// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How points of R^D are shown in 3D: their first coordinates (D <= 3, or
// three chosen ones), or their coordinates on three principal axes of a
// point set (centered on its mean).

#ifndef MANIFOLD_LAB_PROJECTION_H
#define MANIFOLD_LAB_PROJECTION_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <QString>
#include <QVector3D>

#include <array>
#include <vector>

namespace Lab {

class Projection
{
public:
  // The principal axes of `points` when D > 3, else its coordinates.
  void fit(const CGAL::Simplicial_complex_d::Point_cloud_d& points);
  // Coordinates `c` (each below the dimension) of the points.
  void use_coordinates(std::size_t dimension, const std::array<std::size_t, 3>& c);
  QVector3D operator()(const double* p, std::size_t dimension) const;
  const QString& description() const { return description_; }
  // The dimension of the points it projects (0 before the first fit).
  std::size_t dimension() const { return origin_.size(); }

private:
  std::vector<double> origin_;
  std::array<std::vector<double>, 3> axes_;  // each of the dimension (unit or zero vectors)
  QString description_ = "coordinates 1 2 3";
};

} // namespace Lab

#endif // MANIFOLD_LAB_PROJECTION_H
