// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_FILTRATION_H
#define CGAL_SIMPLICIAL_COMPLEX_D_FILTRATION_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef

A filtered simplicial complex: every simplex carries a filtration value, and a
face's value never exceeds that of its cofaces.

Inserting a simplex with value `t` inserts its missing faces with value `t`
and lowers to `t` the value of any face (the simplex included) that had a
larger one, so the filtration stays valid whatever the insertion order.
*/
class Filtration
{
public:
  /// Inserts the simplex spanned by `vertices` and its faces at value `t`.
  /// \throws std::invalid_argument if `t` is NaN.
  template <class VertexRange>
  Simplex_handle insert(const VertexRange& vertices, double t)
  {
    if(std::isnan(t)) throw std::invalid_argument("Filtration: a filtration value is NaN");
    Simplex_handle s = complex_.insert(vertices);
    values_.resize(complex_.dimension() + 1);
    for(int d = 0; d <= complex_.dimension(); ++d)
      values_[d].resize(complex_.number_of_simplices(d), std::numeric_limits<double>::infinity());
    lower(s, t);
    return s;
  }

  /// \overload
  Simplex_handle insert(std::initializer_list<Vertex_id> vertices, double t)
  { return insert<std::initializer_list<Vertex_id>>(vertices, t); }

  /// The filtration value of `s`.
  double value(Simplex_handle s) const { return values_[s.dimension][s.index]; }

  /// The underlying complex.
  const Abstract_simplicial_complex& complex() const { return complex_; }

  /// The subcomplex of the simplices of value at most `t`.
  Abstract_simplicial_complex sublevel_complex(double t) const
  {
    Abstract_simplicial_complex c;
    for(int d = 0; d <= complex_.dimension(); ++d)
      for(Simplex_handle s : complex_.simplices(d))
        if(value(s) <= t) c.insert(complex_.vertices(s));
    return c;
  }

  /// All simplices sorted by value, then dimension, then index: a face always
  /// comes before its cofaces.
  std::vector<Simplex_handle> ordered_simplices() const
  {
    std::vector<Simplex_handle> order;
    order.reserve(complex_.number_of_simplices());
    for(int d = 0; d <= complex_.dimension(); ++d)
      for(Simplex_handle s : complex_.simplices(d)) order.push_back(s);
    std::stable_sort(order.begin(), order.end(), [this](Simplex_handle a, Simplex_handle b) {
      double va = value(a), vb = value(b);
      return va < vb || (va == vb && a.dimension < b.dimension);
    });
    return order;
  }

private:
  // Faces of a simplex of value <= t already have values <= t: stop there.
  void lower(Simplex_handle s, double t)
  {
    double& v = values_[s.dimension][s.index];
    if(v <= t) return;
    v = t;
    boost::container::small_vector<Simplex_handle, 16> facets;
    complex_.facets(s, std::back_inserter(facets));
    for(Simplex_handle f : facets) lower(f, t);
  }

  Abstract_simplicial_complex complex_;
  std::vector<std::vector<double>> values_;
};

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_FILTRATION_H
