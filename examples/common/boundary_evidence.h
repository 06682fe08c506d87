// The sample's own evidence of holes, for a closed reconstruction of a
// surface: chains of boundary points (boundary_point_chains()), reported by
// both tools and the demo, and the warning when they are the rims of holes.
#ifndef MANIFOLD_TOOLS_BOUNDARY_EVIDENCE_H
#define MANIFOLD_TOOLS_BOUNDARY_EVIDENCE_H

#include <CGAL/Simplicial_complex_d/Boundary_evidence.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace manifold_tools {

// At least this many chains of boundary points say holes: closed surfaces
// sampled by area show 0 or 1, spheres with holes of 2.8 spacings in radius
// or more 7 or more (holes under 2.5 spacings: 1 to 3, not always warned).
constexpr std::size_t chains_that_say_holes = 3;

// The report key "sample_boundary".
inline nlohmann::json boundary_chains_json(const CGAL::Simplicial_complex_d::Boundary_point_chains& c)
{
  return {{"boundary_points", c.boundary_points}, {"chains", c.chains.size()}, {"chain_sizes", c.chains},
          {"method", "16 nearest neighbors leaving an angular gap over 120 degrees in their plane; chains of at least "
                     "12 such points among each other's 8 nearest"}};
}

// The warning when a closed reconstruction with the Betti numbers `betti`
// meets `chains_that_say_holes` chains or more; `what_may_have_happened`
// ends it (each method closes holes its own way).
inline std::string closed_over_holes_warning(const CGAL::Simplicial_complex_d::Boundary_point_chains& c,
                                             const std::vector<std::size_t>& betti, const std::string& what_may_have_happened)
{
  std::string sizes, numbers;
  for(std::size_t i = 0; i < c.chains.size() && i < 3; ++i) sizes += (i ? ", " : "") + std::to_string(c.chains[i]);
  for(std::size_t b : betti) numbers += (numbers.empty() ? "" : " ") + std::to_string(b);
  return "the reconstruction is closed (Betti numbers " + numbers + ") but the sample shows the rims of holes (" +
         std::to_string(c.chains.size()) + " chains of boundary points, the largest of " + sizes +
         " points, whose nearest neighbors leave an angular gap on one side): " + what_may_have_happened;
}

} // namespace manifold_tools

#endif // MANIFOLD_TOOLS_BOUNDARY_EVIDENCE_H
