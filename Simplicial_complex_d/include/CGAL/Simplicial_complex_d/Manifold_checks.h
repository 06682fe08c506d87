// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_CHECKS_H
#define CGAL_SIMPLICIAL_COMPLEX_D_MANIFOLD_CHECKS_H

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>
#include <CGAL/Simplicial_complex_d/Coface_index.h>
#include <CGAL/Simplicial_complex_d/Connected_components.h>
#include <CGAL/Simplicial_complex_d/Homology.h>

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

/*!
\ingroup PkgSimplicialComplexDRef
Checks that `complex` is a `k`-pseudo-manifold, possibly with boundary: pure
of dimension `k`, with each `(k-1)`-simplex a face of one (boundary) or two
`k`-simplices. Strong connectivity is not required. The failing simplices are
the `(k-1)`-simplices with more cofaces, or the maximal simplices of the
wrong dimension when it is not pure.
*/
inline Check_result check_pseudomanifold(const Abstract_simplicial_complex& complex, int k)
{
  Check_result r = check_pure(complex, k);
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

/// \cond SKIP_IN_MANUAL
namespace internal {
// Why `link` (of dimension k) is neither a k-sphere nor a k-ball; empty if it is one.
inline std::string why_not_sphere_or_ball(const Abstract_simplicial_complex& link, int k);
} // namespace internal
/// \endcond

/*!
\ingroup PkgSimplicialComplexDRef

Checks that `complex` is a combinatorial `k`-manifold, possibly with boundary:
the link of every vertex is a `(k-1)`-sphere, or a `(k-1)`-ball for a
boundary vertex. A link is accepted as a sphere (a ball) when it is a
connected pseudo-manifold without (with) boundary, has the Z/2 homology of a
sphere (a point), and is itself a combinatorial manifold; this recognises
spheres exactly up to `k = 3`, and homology spheres above. The failing
simplices are the vertices whose link fails.
*/
inline Check_result check_combinatorial_manifold(const Abstract_simplicial_complex& complex, int k)
{
  Check_result r = check_pure(complex, k);
  if(!r.passed || k == 0) return r;
  Coface_index index(complex);
  for(Simplex_handle v : complex.simplices(0)) {
    std::string why = internal::why_not_sphere_or_ball(index.link(v), k - 1);
    if(!why.empty())
      r.fail(complex, v, "the link of vertex " + std::to_string(complex.vertices(v)[0]) + " " + why);
  }
  return r;
}

/// \cond SKIP_IN_MANUAL
namespace internal {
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
