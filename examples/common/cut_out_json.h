// What the tangential tool says of a partial reconstruction: the regions cut
// out where the stars disagree (Tangential_complex::consistent_part()).
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_CUT_OUT_JSON_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_CUT_OUT_JSON_H

#include <CGAL/Tangential_complex_reconstruction/Consistent_part.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>

namespace manifold_tools {

// At most this many regions are listed, the largest first; all are counted.
constexpr std::size_t listed_cut_regions = 20;

inline nlohmann::json cut_out_to_json(const CGAL::Tangential_complex_reconstruction::Consistent_part& part)
{
  nlohmann::json regions = nlohmann::json::array();
  for(std::size_t i = 0; i < part.regions.size() && i < listed_cut_regions; ++i) {
    const auto& r = part.regions[i];
    regions.push_back({{"simplices", r.simplices}, {"vertices", r.vertices}, {"center", r.center}, {"radius", r.radius}});
  }
  return {{"simplices", part.cut_simplices}, {"vertices", part.cut_vertices}, {"regions", part.regions.size()},
          {"largest_regions", regions}, {"long_simplices", part.long_simplices_cut}};
}

// Said whenever long simplices were cut out: the holes they spanned are now boundary.
inline std::string long_cut_warning(const CGAL::Tangential_complex_reconstruction::Consistent_part& part)
{
  return std::to_string(part.long_simplices_cut) + (part.long_simplices_cut == 1 ? " long simplex was" : " long simplices were") +
         " cut out: the holes or gaps they spanned are boundary (--closed keeps them)";
}

// Said when inconsistent simplices are left but every one of them spans a
// hole or gap at the sample's rims: cut out with the long simplices, none is written.
inline std::string spans_only_warning(std::size_t inconsistent_left)
{
  return "the " + std::to_string(inconsistent_left) +
         " inconsistent simplices left all span holes or gaps at the sample's rims and were cut out with the long "
         "simplices: the complex written has none";
}

inline std::string partial_warning(const CGAL::Tangential_complex_reconstruction::Consistent_part& part)
{
  std::ostringstream out;
  out << "the complex is partial: " << part.regions.size() << (part.regions.size() == 1 ? " region" : " regions")
      << " where the stars disagree (" << part.cut_simplices << " simplices) were cut out";
  if(!part.regions.empty()) {
    const auto& r = part.regions.front();
    out << ", the largest (" << r.simplices << " simplices) around (";
    for(std::size_t c = 0; c < r.center.size() && c < 3; ++c) out << (c ? ", " : "") << r.center[c];
    if(r.center.size() > 3) out << ", ...";
    out << ") within " << r.radius;
  }
  out << "; its Betti numbers and boundary are those of the part kept";
  return out.str();
}

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_CUT_OUT_JSON_H
