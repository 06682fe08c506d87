// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The simplices witnesses have witnessed, by dimension, each with a number
// (the smallest value for a filtration, a count of witnesses for the
// multi-scale reconstruction), and the largest complex or filtration made of
// those that qualify.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_WITNESSED_SIMPLICES_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_WITNESSED_SIMPLICES_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Filtration.h>
#include <CGAL/Simplicial_complex_d/internal/Simplex_table.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Witness_complex {
namespace internal {

class Witnessed_simplices
{
public:
  using Vertex = Simplicial_complex_d::Vertex_id;
  using Table = Simplicial_complex_d::internal::Simplex_table;

  // The index of the sorted simplex `v` of `size` vertices, inserted with number `initial` if new.
  Table::Index index(const Vertex* v, std::size_t size, double initial)
  {
    while(tables_.size() < size) {
      tables_.emplace_back(tables_.size() + 1);
      numbers_.emplace_back();
    }
    const auto inserted = tables_[size - 1].insert(v);
    if(inserted.second) numbers_[size - 1].push_back(initial);
    return inserted.first;
  }

  // The number of the sorted simplex `v` of `size` vertices, inserted with `initial` if new.
  double& number(const Vertex* v, std::size_t size, double initial)
  {
    const Table::Index i = index(v, size, initial);
    return numbers_[size - 1][i];
  }

  std::size_t dimensions() const { return tables_.size(); }
  const Table& table(std::size_t d) const { return tables_[d]; }
  double number_at(std::size_t d, std::size_t i) const { return numbers_[d][i]; }
  double& number_at(std::size_t d, std::size_t i) { return numbers_[d][i]; }

  // For each simplex, whether it is in the largest complex whose simplices
  // all satisfy `qualifies(number)`: it qualifies and so do its facets.
  template <class Qualifies>
  std::vector<std::vector<char>> largest_complex(const Qualifies& qualifies) const
  {
    std::vector<std::vector<char>> in(tables_.size());
    std::vector<Vertex> facet;
    for(std::size_t d = 0; d < tables_.size(); ++d) {
      in[d].assign(tables_[d].size(), 0);
      for(std::size_t i = 0; i < tables_[d].size(); ++i) {
        if(!qualifies(numbers_[d][i])) continue;
        in[d][i] = d == 0 || facets_in(d, i, in[d - 1], facet);
      }
    }
    return in;
  }

  // The filtration of the simplices whose facets are all there, each at
  // the largest number of its faces (numbers are smallest values).
  Simplicial_complex_d::Filtration filtration() const
  {
    const double infinity = std::numeric_limits<double>::infinity();
    std::vector<std::vector<double>> value(numbers_);
    std::vector<Vertex> facet;
    Simplicial_complex_d::Filtration f;
    for(std::size_t d = 0; d < tables_.size(); ++d)
      for(std::size_t i = 0; i < tables_[d].size(); ++i) {
        double& v = value[d][i];
        for(std::size_t drop = 0; d > 0 && drop <= d && v < infinity; ++drop) {
          facet_of(d, i, drop, facet);
          const Table::Index j = tables_[d - 1].find(facet.data());
          v = j == Table::npos ? infinity : (std::max)(v, value[d - 1][j]);
        }
        if(v < infinity) f.insert(std::vector<Vertex>(tables_[d].vertices(Table::Index(i)),
                                                      tables_[d].vertices(Table::Index(i)) + d + 1), v);
      }
    return f;
  }

  // The complex of the simplices flagged by `largest_complex()`.
  Simplicial_complex_d::Abstract_simplicial_complex complex_of(const std::vector<std::vector<char>>& in) const
  {
    Simplicial_complex_d::Abstract_simplicial_complex c;
    for(std::size_t d = 0; d < tables_.size(); ++d) {
      c.reserve(int(d), std::size_t(std::count(in[d].begin(), in[d].end(), char(1))));
      for(std::size_t i = 0; i < tables_[d].size(); ++i)
        if(in[d][i]) c.insert(std::vector<Vertex>(tables_[d].vertices(Table::Index(i)),
                                                  tables_[d].vertices(Table::Index(i)) + d + 1));
    }
    return c;
  }

private:
  void facet_of(std::size_t d, std::size_t i, std::size_t drop, std::vector<Vertex>& facet) const
  {
    const Vertex* v = tables_[d].vertices(Table::Index(i));
    facet.assign(v, v + d + 1);
    facet.erase(facet.begin() + std::ptrdiff_t(drop));
  }

  bool facets_in(std::size_t d, std::size_t i, const std::vector<char>& below, std::vector<Vertex>& facet) const
  {
    for(std::size_t drop = 0; drop <= d; ++drop) {
      facet_of(d, i, drop, facet);
      const Table::Index j = tables_[d - 1].find(facet.data());
      if(j == Table::npos || !below[j]) return false;
    }
    return true;
  }

  std::vector<Table> tables_;
  std::vector<std::vector<double>> numbers_;
};

} // namespace internal
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_WITNESSED_SIMPLICES_H
