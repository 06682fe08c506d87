// The tool's --normals: whether the normals a file gives (.xyz, .pwn, PLY)
// are the tangent spaces of the stars, or the stars estimate their own by
// local PCA; and what the report says about it. 'auto' computes the stars
// both ways and keeps the tangent spaces whose stars disagree on fewer
// simplices: measured on CGAL's meshes, smooth normals (a mesh's or a
// scanner's) beat PCA, normals that jump at creases or are noisy lose to it,
// and the stars' disagreement before removal tells which case a file is.
// When the kept ones still leave inconsistencies after their removal, the
// other ones get a removal too, and the complex left with fewer is kept: a
// file's normals never make the result worse than its positions alone.
#ifndef MANIFOLD_TOOLS_NORMALS_OPTION_H
#define MANIFOLD_TOOLS_NORMALS_OPTION_H

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Tangential_complex_reconstruction/Tangent_spaces_from_normals.h>

#include <nlohmann/json.hpp>

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace manifold_tools {

struct Normals_choice
{
  bool use = false;
  std::string why;        // a sentence for the report
  bool compare = false;   // 'auto' with usable normals: the stars computed both ways
  std::size_t with_normals = 0, with_pca = 0;  // their inconsistent simplices, when compared
  bool retried = false;   // both removed, as the first left inconsistencies
  std::size_t left_with_normals = 0, left_with_pca = 0;  // after the removals, when retried
};

// Throws std::invalid_argument for an unknown mode.
inline void check_normals_mode(const std::string& mode)
{
  if(mode != "auto" && mode != "use" && mode != "ignore")
    throw std::invalid_argument("--normals must be 'auto', 'use' or 'ignore', got '" + mode + "'");
}

// Given normals are tangent spaces only for a hypersurface (k = D - 1) and
// only when none is zero; 'use' insists (an error otherwise), 'auto' takes
// them when they can be taken.
inline Normals_choice choose_normals(const std::string& mode, const CGAL::Simplicial_complex_d::Point_cloud_d& normals,
                                     int k, std::size_t D)
{
  check_normals_mode(mode);
  if(mode == "ignore") return {false, normals.empty() ? "the file gives no normals" : "--normals ignore"};
  std::string unusable;
  if(normals.empty()) unusable = "the file gives no normals";
  else if(std::size_t(k) + 1 != D)
    unusable = "normals give the tangent spaces of a hypersurface only (k = D - 1), here k = " + std::to_string(k) +
               " in R^" + std::to_string(D);
  else
    for(std::size_t i = 0; i < normals.size() && unusable.empty(); ++i) {
      bool zero = true;
      for(std::size_t j = 0; j < D; ++j) zero = zero && normals.coordinate(i, j) == 0;
      if(zero) unusable = "the normal of point " + std::to_string(i) + " is zero";
    }
  if(!unusable.empty()) {
    if(mode == "use") throw std::invalid_argument("--normals use: " + unusable);
    return {false, unusable};
  }
  if(mode == "use") return {true, "--normals use"};
  return {true, "the file gives a normal at every point", true};
}

// The complex of `points` with its stars computed (`np`: the constructor's
// named parameters), its tangent spaces from `normals` or by PCA.
template <class Complex, class NamedParameters>
std::unique_ptr<Complex> complex_with_stars(const CGAL::Simplicial_complex_d::Point_cloud_d& points,
                                            const CGAL::Simplicial_complex_d::Point_cloud_d& normals, int k,
                                            const NamedParameters& np, bool with_normals)
{
  using Tangents = CGAL::Tangential_complex_reconstruction::Tangent_spaces_from_normals<typename Complex::Geom_traits>;
  auto tc = with_normals ? std::make_unique<Complex>(points, k, np.tangent_space_map(Tangents(normals)))
                         : std::make_unique<Complex>(points, k, np);
  tc->compute_tangential_complex();
  return tc;
}

// The complex with its stars computed, from the given normals or by PCA as
// `choice` says; compared both ways when it says so, `choice` then updated
// with the verdict.
template <class Complex, class NamedParameters>
std::unique_ptr<Complex> compute_stars(const CGAL::Simplicial_complex_d::Point_cloud_d& points,
                                       const CGAL::Simplicial_complex_d::Point_cloud_d& normals, int k,
                                       const NamedParameters& np, Normals_choice& choice)
{
  std::unique_ptr<Complex> tc = complex_with_stars<Complex>(points, normals, k, np, choice.use);
  if(!choice.use || !choice.compare) return tc;
  choice.with_normals = tc->number_of_inconsistent_simplices();
  if(choice.with_normals == 0) {
    choice.with_pca = std::numeric_limits<std::size_t>::max();  // not needed: none can do better
    return tc;
  }
  std::unique_ptr<Complex> pca = complex_with_stars<Complex>(points, normals, k, np, false);
  choice.with_pca = pca->number_of_inconsistent_simplices();
  const std::string counts = " (" + std::to_string(choice.with_normals) + " inconsistent simplices from the normals, " +
                             std::to_string(choice.with_pca) + " by PCA)";
  if(choice.with_pca < choice.with_normals) {
    choice.use = false;
    choice.why = "the file's normals were compared with local PCA, whose stars disagree less" + counts;
    return pca;
  }
  choice.why = "the file's normals were compared with local PCA, and their stars disagree less" + counts;
  return tc;
}

// After `remove` (the removal, on a complex) left inconsistencies in `tc`,
// chosen by compute_stars(), the other tangent spaces get their stars and
// removal, and the complex left with fewer inconsistent simplices is kept
// (`before`: its count before removal).
template <class Complex, class NamedParameters, class Removal>
void retry_with_the_other_tangent_spaces(std::unique_ptr<Complex>& tc, std::size_t& before,
                                         const CGAL::Simplicial_complex_d::Point_cloud_d& points,
                                         const CGAL::Simplicial_complex_d::Point_cloud_d& normals, int k,
                                         const NamedParameters& np, Normals_choice& choice, const Removal& remove)
{
  if(!choice.compare || choice.with_pca == std::numeric_limits<std::size_t>::max() ||
     tc->number_of_inconsistent_simplices() == 0)
    return;
  std::unique_ptr<Complex> other = complex_with_stars<Complex>(points, normals, k, np, !choice.use);
  const std::size_t other_before = other->number_of_inconsistent_simplices();
  remove(*other);
  const std::size_t left = tc->number_of_inconsistent_simplices(), other_left = other->number_of_inconsistent_simplices();
  choice.retried = true;
  choice.left_with_normals = choice.use ? left : other_left;
  choice.left_with_pca = choice.use ? other_left : left;
  const std::string counts = std::to_string(choice.left_with_normals) + " inconsistent simplices from the normals, " +
                             std::to_string(choice.left_with_pca) + " by PCA";
  if(other_left < left) {
    tc = std::move(other);
    before = other_before;
    choice.use = !choice.use;
    choice.why += "; after the removal, tried both ways, " + counts + ": " +
                  (choice.use ? "the normals" : "PCA") + " kept";
  } else {
    choice.why += "; after the removal, tried both ways, " + counts;
  }
}

inline nlohmann::json normals_to_json(const Normals_choice& c, const std::string& mode)
{
  nlohmann::json j = {{"source", c.use ? "normals" : "pca"}, {"normals_mode", mode}, {"why", c.why}};
  if(c.compare && c.with_pca != std::numeric_limits<std::size_t>::max())
    j["inconsistent_simplices"] = {{"normals", c.with_normals}, {"pca", c.with_pca}};
  j["retried"] = c.retried;
  if(c.retried) j["inconsistent_simplices_left"] = {{"normals", c.left_with_normals}, {"pca", c.left_with_pca}};
  return j;
}

} // namespace manifold_tools

#endif // MANIFOLD_TOOLS_NORMALS_OPTION_H
