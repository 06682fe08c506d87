// The sparsification radius a user gives as text: empty (none), 'auto' (the
// median distance to the nearest neighbor) or a positive radius.
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_SPARSIFICATION_RADIUS_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_SPARSIFICATION_RADIUS_H

#include <CGAL/Simplicial_complex_d/Sparse_sample.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace manifold_tools {

// 0 for none; throws std::invalid_argument for anything but a positive radius or 'auto'.
inline double sparsification_radius(const std::string& text, const CGAL::Simplicial_complex_d::Point_cloud_d& points)
{
  if(text.empty()) return 0;
  if(text == "auto") return CGAL::Simplicial_complex_d::median_nearest_neighbor_distance(points);
  std::size_t used = 0;
  double r = -1;
  try { r = std::stod(text, &used); } catch(const std::exception&) { used = 0; }
  if(used != text.size() || !(r > 0) || !std::isfinite(r))
    throw std::invalid_argument("--sparsify must be a positive radius or 'auto', got '" + text + "'");
  return r;
}

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_SPARSIFICATION_RADIUS_H
