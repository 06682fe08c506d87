// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_CHECKS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_CHECKS_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Coface_index.h>
#include <CGAL/Simplicial_complex_d/Connected_components.h>
#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <array>

#include <string>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {

/*!
\ingroup PkgSimplicialComplexDRef
Outcome of one manifold check: whether it passed, why not, and the simplices
that fail it.
*/
struct Check_result
{
  /// Whether the complex passed the check.
  bool passed = true;
  /// Why the first failing simplex fails; empty when the check passed.
  std::string reason;
  /// The failing simplices, each as its sorted vertices.
  std::vector<Abstract_simplicial_complex::Simplex> failing_simplices;
  /// For the pseudo-manifold check: the boundary facets (in exactly one top simplex).
  std::vector<Abstract_simplicial_complex::Simplex> boundary_facets;

  /// \cond SKIP_IN_MANUAL
  void fail(const Abstract_simplicial_complex& c, Simplex_handle s, const std::string& why)
  {
    if(passed) reason = why;
    passed = false;
    failing_simplices.push_back(c.simplex(s));
  }
  /// \endcond
};

/// \cond SKIP_IN_MANUAL
namespace internal {
inline std::string simplex_to_string(const Abstract_simplicial_complex& c, Simplex_handle s)
{
  std::string out = "[";
  for(Vertex_id v : c.vertices(s)) out += (out.size() > 1 ? " " : "") + std::to_string(v);
  return out + "]";
}
} // namespace internal
/// \endcond

/*!
\ingroup PkgSimplicialComplexDRef
Checks that `complex` is pure of dimension `k`: every maximal simplex has
dimension `k`. The failing simplices are the maximal simplices of another dimension.
*/
inline Check_result check_pure(const Abstract_simplicial_complex& complex, int k)
{
  Check_result r;
  if(complex.number_of_vertices() == 0) { r.passed = false; r.reason = "the complex is empty"; return r; }
  for(Simplex_handle s : complex.maximal_simplices())
    if(s.dimension != k)
      r.fail(complex, s, "maximal simplex " + internal::simplex_to_string(complex, s) + " has dimension " +
                             std::to_string(s.dimension) + ", not " + std::to_string(k));
  return r;
}

/// \cond SKIP_IN_MANUAL
namespace internal {
// check_pseudomanifold() once check_pure() gave `r` (manifold_report() runs check_pure() once for all checks).
inline Check_result pseudomanifold_given_pure(const Abstract_simplicial_complex& complex, int k, Check_result r)
{
  if(!r.passed || k == 0) return r;
  std::vector<unsigned> cofaces(complex.number_of_simplices(k - 1), 0);
  std::vector<Simplex_handle> facets;
  for(Simplex_handle s : complex.simplices(k)) {
    facets.clear();
    complex.facets(s, std::back_inserter(facets));
    for(Simplex_handle f : facets) ++cofaces[f.index];
  }
  for(Simplex_handle f : complex.simplices(k - 1)) {
    if(cofaces[f.index] == 1) r.boundary_facets.push_back(complex.simplex(f));
    else if(cofaces[f.index] > 2)
      r.fail(complex, f, "simplex " + internal::simplex_to_string(complex, f) + " is a face of " +
                             std::to_string(cofaces[f.index]) + " simplices of dimension " + std::to_string(k));
  }
  return r;
}
} // namespace internal
/// \endcond

/*!
\ingroup PkgSimplicialComplexDRef
Checks that `complex` is a `k`-pseudo-manifold, possibly with boundary: pure
of dimension `k`, with each `(k-1)`-simplex a face of one (boundary) or two
`k`-simplices. Strong connectivity is not required. The failing simplices are
the `(k-1)`-simplices with more cofaces, or the maximal simplices of the
wrong dimension when it is not pure.
*/
inline Check_result check_pseudomanifold(const Abstract_simplicial_complex& complex, int k)
{ return internal::pseudomanifold_given_pure(complex, k, check_pure(complex, k)); }

/// \cond SKIP_IN_MANUAL
namespace internal {
// Why `link` (of dimension k) is neither a k-sphere nor a k-ball; empty if it is one.
inline std::string why_not_sphere_or_ball(const Abstract_simplicial_complex& link, int k);
template <class ConcurrencyTag>
Check_result combinatorial_manifold_given_pure(const Abstract_simplicial_complex& complex, int k, Check_result r);

// For a pure 2-complex: whether the link of the vertex `v` is one cycle or one
// path, read off its star without building the link. It accepts what
// why_not_sphere_or_ball() accepts for k = 1; a vertex it refuses goes to
// that test, which says why.
inline bool link_is_cycle_or_path(const Abstract_simplicial_complex& complex, const Coface_index& index,
                                  Simplex_handle v)
{
  using Edge = std::array<Vertex_id, 2>;
  boost::container::small_vector<Edge, 16> edges;  // the link's edges
  std::size_t vertices = 0;                          // the link's vertices
  const Vertex_id center = complex.vertices(v)[0];
  for(Simplex_handle t : index.star(v)) {
    if(t.dimension == 1) ++vertices;
    else if(t.dimension == 2) {
      Vertex_range tv = complex.vertices(t);
      Edge e{};
      std::remove_copy(tv.begin(), tv.end(), e.begin(), center);
      edges.push_back(e);
    } else if(t.dimension > 2) return false;
  }
  if(edges.empty()) return false;
  // Each link vertex in one or two edges, none or two of them ends, and a
  // walk from an end (or anywhere on a cycle) uses every edge.
  auto degree = [&](Vertex_id a) {
    std::size_t d = 0;
    for(const Edge& e : edges) d += (e[0] == a) + (e[1] == a);
    return d;
  };
  std::size_t ends = 0;
  Vertex_id start = edges[0][0];
  for(const Edge& e : edges)
    for(Vertex_id a : e) {
      const std::size_t d = degree(a);
      if(d > 2) return false;
      if(d == 1) { ++ends; start = a; }
    }
  if(ends != 0 && ends != 2) return false;
  // Degrees 1 and 2 only: the edges have edges + ends / 2 distinct vertices;
  // fewer than the link's means a link vertex in no link edge.
  if(edges.size() + ends / 2 != vertices) return false;
  boost::container::small_vector<char, 16> used(edges.size(), 0);
  std::size_t walked = 0;
  for(Vertex_id at = start;;) {
    std::size_t next = edges.size();
    for(std::size_t i = 0; i < edges.size() && next == edges.size(); ++i)
      if(!used[i] && (edges[i][0] == at || edges[i][1] == at)) next = i;
    if(next == edges.size()) break;
    used[next] = 1;
    ++walked;
    at = edges[next][0] == at ? edges[next][1] : edges[next][0];
  }
  return walked == edges.size();
}
} // namespace internal
/// \endcond

/*!
\ingroup PkgSimplicialComplexDRef

Checks that `complex` is a combinatorial `k`-manifold, possibly with boundary:
the link of every vertex is a `(k-1)`-sphere, or a `(k-1)`-ball for a
boundary vertex. A link is accepted as a sphere (a ball) when it is a
connected pseudo-manifold without (with) boundary, has the Z/2 homology of a
sphere (a point), and is itself a combinatorial manifold; this recognizes
spheres exactly up to `k = 3`, and homology spheres above. The failing
simplices are the vertices whose link fails. With `CGAL::Parallel_tag` (which
needs TBB) the links are tested in parallel, with the same result.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag>
Check_result check_combinatorial_manifold(const Abstract_simplicial_complex& complex, int k)
{ return internal::combinatorial_manifold_given_pure<ConcurrencyTag>(complex, k, check_pure(complex, k)); }

/// \cond SKIP_IN_MANUAL
namespace internal {
// check_combinatorial_manifold() once check_pure() gave `r`.
template <class ConcurrencyTag>
Check_result combinatorial_manifold_given_pure(const Abstract_simplicial_complex& complex, int k, Check_result r)
{
  if(!r.passed || k == 0) return r;
  const Coface_index index(complex);
  // The links are tested in parallel by blocks, the failures recorded in
  // vertex order (so that the result does not depend on the threads).
  const std::size_t n = complex.number_of_vertices(), block = std::size_t(1) << 14;
  std::vector<std::string> why;
  for(std::size_t begin = 0; begin < n; begin += block) {
    why.assign((std::min)(block, n - begin), std::string());
    internal::parallel_for<ConcurrencyTag>(why.size(), [&](std::size_t i) {
      const Simplex_handle v{0, Simplex_handle::Index(begin + i)};
      if(k == 2 && internal::link_is_cycle_or_path(complex, index, v)) return;
      why[i] = internal::why_not_sphere_or_ball(index.link(v), k - 1);
    });
    for(std::size_t i = 0; i < why.size(); ++i)
      if(!why[i].empty()) {
        const Simplex_handle v{0, Simplex_handle::Index(begin + i)};
        r.fail(complex, v, "the link of vertex " + std::to_string(complex.vertices(v)[0]) + " " + why[i]);
      }
  }
  return r;
}

inline std::string why_not_sphere_or_ball(const Abstract_simplicial_complex& link, int k)
{
  const std::string shape = "a " + std::to_string(k) + "-sphere or " + std::to_string(k) + "-ball";
  if(k == 0) {
    std::size_t n = link.number_of_vertices();
    bool ok = link.dimension() == 0 && (n == 1 || n == 2);
    return ok ? std::string() : "has " + std::to_string(n) + " vertices" +
                                    (link.dimension() > 0 ? " and dimension " + std::to_string(link.dimension()) : "") +
                                    ", not " + shape;
  }
  Check_result pm = check_pseudomanifold(link, k);
  if(!pm.passed) return "is not " + shape + ": " + pm.reason;
  std::size_t components = connected_components(link).count;
  if(components != 1) return "has " + std::to_string(components) + " connected components, not " + shape;
  std::vector<std::size_t> betti = betti_numbers(link);
  bool ball = !pm.boundary_facets.empty();
  for(int d = 1; d <= k; ++d) {
    std::size_t expected = (!ball && d == k) ? 1 : 0;
    if(betti[d] != expected)
      return "has Betti number b" + std::to_string(d) + " = " + std::to_string(betti[d]) + ", not " +
             (ball ? "a " + std::to_string(k) + "-ball" : "a " + std::to_string(k) + "-sphere");
  }
  if(k >= 2) {
    Check_result inner = check_combinatorial_manifold(link, k);
    if(!inner.passed) return "is not a combinatorial manifold: " + inner.reason;
  }
  return std::string();
}
} // namespace internal
/// \endcond

} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_CHECKS_H
