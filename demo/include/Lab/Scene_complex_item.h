// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A simplicial complex on points of R^D: its edges and triangles are drawn,
// those of the marked simplices (say, the inconsistent ones) in red, those
// of the boundary facets in blue.

#ifndef MANIFOLD_LAB_SCENE_COMPLEX_ITEM_H
#define MANIFOLD_LAB_SCENE_COMPLEX_ITEM_H

#include <Lab/Scene_item.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <algorithm>

namespace Lab {

class Scene_complex_item : public Scene_item
{
public:
  using Complex = CGAL::Simplicial_complex_d::Abstract_simplicial_complex;
  using Simplex = std::vector<CGAL::Simplicial_complex_d::Vertex_id>;

  Scene_complex_item(QString name, Shared_points points, Complex complex, const std::vector<Simplex>& marked = {},
                     const std::vector<Simplex>& boundary = {})
    : Scene_item(std::move(name), std::move(points), QColor(120, 190, 120)), complex_(std::move(complex)),
      marked_(marked.size())
  {
    for(int d = 0; d <= (std::min)(2, complex_.dimension()); ++d)
      for(auto s : complex_.simplices(d)) {
        std::vector<std::uint32_t>& out = d == 0 ? drawing_.points : d == 1 ? drawing_.edges : drawing_.triangles;
        for(auto v : complex_.vertices(s)) out.push_back(std::uint32_t(v));
      }
    for(const Simplex& s : marked) add_faces(s, drawing_.marked_edges, drawing_.marked_triangles);
    for(const Simplex& s : boundary) add_faces(s, drawing_.boundary_edges, drawing_.boundary_triangles);
  }

  const Complex& complex() const { return complex_; }
  const Complex* as_complex() const override { return &complex_; }
  std::size_t number_of_marked_simplices() const { return marked_; }
  // A summary to show with it, such as its Betti numbers.
  const QString& summary() const { return summary_; }
  void set_summary(const QString& s) { summary_ = s; }

  QString description() const override
  {
    QString f;
    for(std::size_t n : complex_.f_vector()) f += (f.isEmpty() ? "" : " ") + QString::number(n);
    return QString("complex of dimension %1, f-vector %2, %3 marked simplices").arg(complex_.dimension()).arg(f).arg(marked_);
  }
  const Item_drawing& drawing() const override { return drawing_; }
  std::vector<Drawing_batch> draw(const Projector& at) const override { return batches_of(drawing_, 2.f, at); }

private:
  // The edges and triangles of `s` (all of it when it is one of them).
  static void add_faces(const Simplex& s, std::vector<std::uint32_t>& edges, std::vector<std::uint32_t>& triangles)
  {
    for(std::size_t i = 0; i < s.size(); ++i)
      for(std::size_t j = i + 1; j < s.size(); ++j) {
        edges.insert(edges.end(), {std::uint32_t(s[i]), std::uint32_t(s[j])});
        for(std::size_t l = j + 1; l < s.size(); ++l)
          triangles.insert(triangles.end(), {std::uint32_t(s[i]), std::uint32_t(s[j]), std::uint32_t(s[l])});
      }
  }

  Complex complex_;
  std::size_t marked_;
  QString summary_;
  Item_drawing drawing_;
};

} // namespace Lab

#endif // MANIFOLD_LAB_SCENE_COMPLEX_ITEM_H
