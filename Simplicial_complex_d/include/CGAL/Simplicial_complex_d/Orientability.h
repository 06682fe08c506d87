// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_ORIENTABILITY_H
#define CGAL_SIMPLICIAL_COMPLEX_D_ORIENTABILITY_H

#include <CGAL/Simplicial_complex_d/Manifold_checks.h>

#include <array>
#include <deque>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef

Checks that the `k`-pseudo-manifold `complex` is orientable: its `k`-simplices
can be oriented so that the two that share a `(k-1)`-face induce opposite
orientations on it. Each connected component is oriented by a breadth-first
walk from its first simplex; the failing simplices are the pairs of
`k`-simplices found inconsistent. Fails with the pseudo-manifold check's reason
when `complex` is not a pseudo-manifold.
*/
inline Check_result check_orientable(const Abstract_simplicial_complex& complex, int k);

/// \cond SKIP_IN_MANUAL
namespace internal {
// check_orientable() once check_pseudomanifold() gave `r`.
inline Check_result orientable_given_pseudomanifold(const Abstract_simplicial_complex& complex, int k, Check_result r)
{
  r.boundary_facets.clear();
  if(!r.passed || k == 0) return r;

  // For each (k-1)-face, its (at most two) k-cofaces and the position of the
  // vertex they omit; the sign of that position gives the induced orientation.
  const auto none = Simplex_handle::Index(-1);
  std::vector<std::array<Simplex_handle::Index, 2>> coface(complex.number_of_simplices(k - 1), {none, none});
  std::vector<std::array<int, 2>> omitted(coface.size());
  std::vector<Simplex_handle> facets;
  std::vector<Simplex_handle::Index> facets_of;  // the k + 1 facets of each k-simplex, found once
  facets_of.reserve(complex.number_of_simplices(k) * std::size_t(k + 1));
  for(Simplex_handle s : complex.simplices(k)) {
    facets.clear();
    complex.facets(s, std::back_inserter(facets));
    for(int p = 0; p <= k; ++p) {
      facets_of.push_back(facets[p].index);
      int slot = coface[facets[p].index][0] == none ? 0 : 1;
      coface[facets[p].index][slot] = s.index;
      omitted[facets[p].index][slot] = p;
    }
  }

  std::vector<int> orientation(complex.number_of_simplices(k), 0);
  std::deque<Simplex_handle::Index> queue;
  for(Simplex_handle start : complex.simplices(k)) {
    if(orientation[start.index] != 0) continue;
    orientation[start.index] = 1;
    queue.push_back(start.index);
    while(!queue.empty()) {
      Simplex_handle s{k, queue.front()};
      queue.pop_front();
      for(int p = 0; p <= k; ++p) {
        const Simplex_handle f{k - 1, facets_of[std::size_t(s.index) * std::size_t(k + 1) + std::size_t(p)]};
        const auto& c = coface[f.index];
        if(c[1] == none) continue;  // boundary face
        int mine = c[0] == s.index ? 0 : 1, other = 1 - mine;
        int sign_mine = (omitted[f.index][mine] % 2 ? -1 : 1) * orientation[s.index];
        int sign_other = omitted[f.index][other] % 2 ? -1 : 1;
        int wanted = -sign_mine * sign_other;  // the neighbor must induce -sign_mine
        int& o = orientation[c[other]];
        if(o == 0) { o = wanted; queue.push_back(c[other]); }
        else if(o != wanted && c[other] > s.index) {  // report each conflicting pair once
          Simplex_handle t{k, c[other]};
          r.fail(complex, s, "simplices " + internal::simplex_to_string(complex, s) + " and " +
                                 internal::simplex_to_string(complex, t) +
                                 " induce the same orientation on their common face");
          r.failing_simplices.push_back(complex.simplex(t));
        }
      }
    }
  }
  return r;
}
} // namespace internal
/// \endcond

inline Check_result check_orientable(const Abstract_simplicial_complex& complex, int k)
{ return internal::orientable_given_pseudomanifold(complex, k, check_pseudomanifold(complex, k)); }

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_ORIENTABILITY_H
