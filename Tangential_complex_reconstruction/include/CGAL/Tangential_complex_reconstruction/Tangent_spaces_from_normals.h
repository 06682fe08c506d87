// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_TANGENT_SPACES_FROM_NORMALS_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_TANGENT_SPACES_FROM_NORMALS_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>

#include <CGAL/Epick_d.h>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {

/*!
\ingroup PkgTangentialComplexReconstructionRef

The tangent spaces of a hypersurface (`k = D - 1`, a surface in
R<sup>3</sup>) given by a normal at each point: the tangent space of point
`i` is the hyperplane orthogonal to normal `i`. It is what
`Tangential_complex` takes as `tangent_space_map` when a file gives normals
(`Simplicial_complex_d::IO::Point_file_content::normals`, of any length and
orientation).

\cgalModels{ReadablePropertyMap}

It maps the point index (`std::size_t`) to `D - 1` vectors of type
`Traits::Vector_d` spanning the tangent space.

\tparam Traits a model of `TangentialComplexInputTraits`, default
`CGAL::Epick_d<CGAL::Dynamic_dimension_tag>`.
*/
template <class Traits = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>>
class Tangent_spaces_from_normals
{
public:
  /// The point index.
  using key_type = std::size_t;
  /// The `D - 1` vectors spanning the tangent space.
  using value_type = std::vector<typename Traits::Vector_d>;
  /// Computed on each access: returned by value.
  using reference = value_type;
  /// A readable property map.
  using category = boost::readable_property_map_tag;

  /// Refers to `normals` (one per point, of the points' dimension), which must outlive the map.
  explicit Tangent_spaces_from_normals(const Simplicial_complex_d::Point_cloud_d& normals) : normals_(&normals) {}

  /// The `D - 1` vectors orthogonal to normal `i`.
  /// \throws std::invalid_argument when normal `i` is missing, zero or not finite.
  friend value_type get(const Tangent_spaces_from_normals& map, std::size_t i)
  {
    const Simplicial_complex_d::Point_cloud_d& normals = *map.normals_;
    if(i >= normals.size())
      throw std::invalid_argument("no normal is given for point " + std::to_string(i) + ": there are " +
                                  std::to_string(normals.size()) + " normals");
    const std::size_t D = normals.dimension();
    const double* n = normals.point(i);
    double squared = 0;
    std::size_t largest = 0;
    for(std::size_t j = 0; j < D; ++j) {
      squared += n[j] * n[j];
      if(std::abs(n[j]) > std::abs(n[largest])) largest = j;
    }
    if(!(squared > 0) || !std::isfinite(squared))
      throw std::invalid_argument("the normal given at point " + std::to_string(i) + " is " +
                                  (squared == 0 ? "zero" : "not finite") + ": it gives no tangent space");
    // The axes but the one nearest the normal, less their part along it: D - 1 independent vectors.
    value_type vectors;
    std::vector<double> v(D);
    for(std::size_t j = 0; j < D; ++j) {
      if(j == largest) continue;
      for(std::size_t c = 0; c < D; ++c) v[c] = (c == j ? 1. : 0.) - n[j] * n[c] / squared;
      vectors.emplace_back(v.begin(), v.end());
    }
    return vectors;
  }

private:
  const Simplicial_complex_d::Point_cloud_d* normals_;
};

} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_TANGENT_SPACES_FROM_NORMALS_H
