// The sparsification radius a user gives as text: empty (none), 'auto' (the
// median distance to the nearest neighbor) or a positive radius; and the
// points thinned to an epsilon-net of that radius.
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_SPARSIFICATION_RADIUS_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_SPARSIFICATION_RADIUS_H

#include <CGAL/Simplicial_complex_d/Sparse_sample.h>

#include <cmath>
#include <stdexcept>
#include <cstdint>
#include <string>
#include <vector>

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

// The indices of an epsilon-net of `points` of radius `radius` > 0, whose
// points a reconstruction of dimension k takes instead of all of them;
// refused when it keeps fewer than k + 2 points.
inline std::vector<std::uint32_t> sparsified(const CGAL::Simplicial_complex_d::Point_cloud_d& points,
                                                            double radius, int k)
{
  const std::vector<std::uint32_t> kept = CGAL::Simplicial_complex_d::epsilon_net(points, radius);
  if(kept.size() < std::size_t(k) + 2)
    throw std::invalid_argument("the sparsification radius " + std::to_string(radius) + " keeps " +
                                std::to_string(kept.size()) + " points, fewer than k + 2");
  return kept;
}

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_SPARSIFICATION_RADIUS_H
