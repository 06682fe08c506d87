// The intrinsic dimension the tools estimate when it is not given, as their
// reports give it, and the warning when the scales disagree.
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_ESTIMATED_DIMENSION_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_ESTIMATED_DIMENSION_H

#include <CGAL/Simplicial_complex_d/Intrinsic_dimension.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace manifold_tools {

// Estimates k (at most max_dimension when it is positive), writes
// report["intrinsic_dimension"] and returns k.
inline int estimate_dimension_into(const CGAL::Simplicial_complex_d::Point_cloud_d& points, nlohmann::json& report,
                                   int max_dimension = 0)
{
  namespace SC = CGAL::Simplicial_complex_d;
  const SC::Neighbor_search_d search(points);
  const SC::Intrinsic_dimension_across_scales e = SC::estimate_intrinsic_dimension_across_scales(points, search, max_dimension);
  nlohmann::json by_scale = nlohmann::json::object();
  for(const SC::Intrinsic_dimension_estimate& s : e.by_scale) by_scale[std::to_string(s.neighbors)] = s.dimension;
  report["intrinsic_dimension"] = {{"value", e.estimate.dimension},
                                   {"source", "estimated"},
                                   {"mean_local_dimension", e.estimate.mean_local_dimension},
                                   {"agreement", e.estimate.agreement},
                                   {"by_neighbors", by_scale},
                                   {"method", "local PCA, 90% of the variance of 20 neighbors, majority vote"}};
  if(e.uncapped_dimension != e.estimate.dimension) report["intrinsic_dimension"]["uncapped_value"] = e.uncapped_dimension;
  if(!e.warning.empty()) report["intrinsic_dimension"]["warning"] = e.warning;
  return e.estimate.dimension;
}

// The estimate's warning, if any, put first in a tool's warnings: it came first.
inline void add_dimension_warning(const nlohmann::json& report, std::vector<std::string>& warnings)
{
  const auto d = report.find("intrinsic_dimension");
  if(d != report.end() && d->contains("warning")) warnings.insert(warnings.begin(), (*d)["warning"].get<std::string>());
}

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_ESTIMATED_DIMENSION_H
