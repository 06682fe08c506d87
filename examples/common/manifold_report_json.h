// JSON and text renderings of a Manifold_report, shared by the command-line tools.
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_MANIFOLD_REPORT_JSON_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_MANIFOLD_REPORT_JSON_H

#include <CGAL/Simplicial_complex_d/Manifold_report.h>
#include <CGAL/Simplicial_complex_d/IO/internal/write_file.h>

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

namespace manifold_tools {

inline nlohmann::json check_to_json(const CGAL::Simplicial_complex_d::Check_result& c, std::size_t max_listed = 20)
{
  nlohmann::json j = {{"passed", c.passed}, {"failing_count", c.failing_simplices.size()}};
  if(!c.passed) j["reason"] = c.reason;
  nlohmann::json listed = nlohmann::json::array();
  for(std::size_t i = 0; i < c.failing_simplices.size() && i < max_listed; ++i) listed.push_back(c.failing_simplices[i]);
  j["failing_simplices"] = listed;
  return j;
}

// The boundary of the complex: its facets, components and Z/2 Betti numbers (empty list without boundary).
inline nlohmann::json boundary_to_json(const CGAL::Simplicial_complex_d::Manifold_report& r)
{
  return {{"facets", r.pseudomanifold.boundary_facets.size()},
          {"components", r.boundary_components},
          {"betti_numbers_z2", r.boundary_betti_numbers}};
}

inline nlohmann::json report_to_json(const CGAL::Simplicial_complex_d::Manifold_report& r)
{
  return {{"intrinsic_dimension", r.intrinsic_dimension},
          {"f_vector", r.f_vector},
          {"euler_characteristic", r.euler_characteristic},
          {"betti_numbers", r.betti_numbers},
          {"connected_components", r.connected_components},
          {"is_manifold", r.is_manifold()},
          {"boundary_facets", r.pseudomanifold.boundary_facets.size()},
          {"has_boundary", r.has_boundary()},
          {"boundary", boundary_to_json(r)},
          {"checks",
           {{"pure", check_to_json(r.pure)},
            {"pseudomanifold", check_to_json(r.pseudomanifold)},
            {"combinatorial_manifold", check_to_json(r.combinatorial_manifold)},
            {"orientable", check_to_json(r.orientable)}}}};
}

// Writes `j` to `path` atomically (a temporary file renamed into place).
inline void write_json_report(const std::string& path, const nlohmann::json& j)
{
  CGAL::Simplicial_complex_d::IO::internal::write_file(path, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
}

inline void print_report(std::ostream& out, const CGAL::Simplicial_complex_d::Manifold_report& r)
{
  auto list = [](const auto& v) {
    std::string s;
    for(auto x : v) s += (s.empty() ? "" : " ") + std::to_string(x);
    return s;
  };
  auto check = [&](const char* name, const CGAL::Simplicial_complex_d::Check_result& c) {
    out << "  " << name << ": " << (c.passed ? "yes" : "no");
    if(!c.passed) out << " (" << c.failing_simplices.size() << " failing; " << c.reason << ")";
    out << '\n';
  };
  out << "f-vector: " << list(r.f_vector) << "\n"
      << "Euler characteristic: " << r.euler_characteristic << "\n"
      << "Betti numbers (Z/2): " << list(r.betti_numbers) << "\n"
      << "connected components: " << r.connected_components << "\n"
      << "manifold checks for dimension " << r.intrinsic_dimension << ":\n";
  check("pure", r.pure);
  check("pseudo-manifold", r.pseudomanifold);
  check("combinatorial manifold", r.combinatorial_manifold);
  check("orientable", r.orientable);
  out << "  boundary facets: " << r.pseudomanifold.boundary_facets.size() << "\n";
  if(r.has_boundary())
    out << "boundary: " << r.boundary_components << (r.boundary_components == 1 ? " component" : " components")
        << ", Betti numbers (Z/2) " << list(r.boundary_betti_numbers) << "\n";
  else
    out << "boundary: none (a closed manifold if the checks pass)\n";
}

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_MANIFOLD_REPORT_JSON_H
