// Z/2 Betti numbers and persistence of a fine triangulated torus and 3-torus,
// ours and GUDHI's (Simplex_tree + Persistent_cohomology over Z/2), each side
// in its own forked child so that its peak memory is its own.
//
// Usage: benchmark_homology [n m l]   (the n x m grid torus has 6nm simplices,
// the l x l x l grid 3-torus 26 l^3; default 500 334 33, about 10^6 each)
#include <CGAL/Simplicial_complex_d.h>

#ifdef MR_WITH_GUDHI
#include <gudhi/Persistent_cohomology.h>
#include <gudhi/Simplex_tree.h>
#endif

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "../common/run_in_child.h"
#include "../../examples/common/seconds_since.h"

namespace SC = CGAL::Simplicial_complex_d;

namespace {

struct Measure
{
  double build = 0, betti = 0, persistence = 0;
  long peak_kb = 0;
  bool ran = false;
  std::size_t simplices = 0;
  int betti_numbers[4] = {-1, -1, -1, -1};
  std::size_t bars = 0;
};

using manifold_tools::since;

using Simplices = std::vector<std::vector<SC::Vertex_id>>;

// The height filtration: a top simplex enters at the largest first grid
// coordinate of its vertices (vertex id / layer).
double height(const std::vector<SC::Vertex_id>& s, SC::Vertex_id layer)
{
  return double(*std::max_element(s.begin(), s.end()) / layer);
}

void copy_betti(const std::vector<std::size_t>& b, Measure& r)
{
  for(std::size_t d = 0; d < b.size() && d < 4; ++d) r.betti_numbers[d] = int(b[d]);
}

Measure ours(const Simplices& triangles, SC::Vertex_id m)
{
  Measure r;
  auto t = std::chrono::steady_clock::now();
  SC::Abstract_simplicial_complex c;
  for(const auto& tri : triangles) c.insert(tri);
  r.build = since(t);
  r.simplices = c.number_of_simplices();
  t = std::chrono::steady_clock::now();
  copy_betti(SC::betti_numbers(c), r);
  r.betti = since(t);
  t = std::chrono::steady_clock::now();
  SC::Filtration f;
  for(const auto& tri : triangles) f.insert(tri, height(tri, m));
  r.bars = SC::persistence_barcode(f).size();
  r.persistence = since(t);
  return r;
}

#ifdef MR_WITH_GUDHI
Measure gudhi(const Simplices& triangles, SC::Vertex_id m)
{
  // The options GUDHI recommends for persistence (no key, no extra links).
  using ST = Gudhi::Simplex_tree<Gudhi::Simplex_tree_options_fast_persistence>;
  using Field = Gudhi::persistent_cohomology::Field_Zp;
  Measure r;
  auto t = std::chrono::steady_clock::now();
  ST st;
  for(const auto& tri : triangles) st.insert_simplex_and_subfaces(tri, 0.);
  r.build = since(t);
  r.simplices = st.num_simplices();
  t = std::chrono::steady_clock::now();
  {
    // persistence_dim_max = true: otherwise the top dimension is skipped.
    Gudhi::persistent_cohomology::Persistent_cohomology<ST, Field> pcoh(st, true);
    pcoh.init_coefficients(2);
    pcoh.compute_persistent_cohomology();
    std::vector<int> b = pcoh.betti_numbers();
    copy_betti(std::vector<std::size_t>(b.begin(), b.end()), r);
  }
  r.betti = since(t);
  t = std::chrono::steady_clock::now();
  ST filtered;
  for(const auto& tri : triangles) filtered.insert_simplex_and_subfaces(tri, height(tri, m));
  filtered.make_filtration_non_decreasing();
  Gudhi::persistent_cohomology::Persistent_cohomology<ST, Field> pcoh(filtered, true);
  pcoh.init_coefficients(2);
  pcoh.compute_persistent_cohomology();
  r.bars = pcoh.get_persistent_pairs().size();
  r.persistence = since(t);
  return r;
}
#endif

void print(const char* name, const Measure& r)
{
  std::printf("%-8s simplices %zu  build %.3f s  betti %.3f s (%d %d %d %d)  persistence %.3f s (%zu bars)  peak %.0f MB\n",
              name, r.simplices, r.build, r.betti, r.betti_numbers[0], r.betti_numbers[1], r.betti_numbers[2], r.betti_numbers[3], r.persistence, r.bars,
              r.peak_kb / 1024.);
}

} // namespace

void compare(const char* name, const SC::Abstract_simplicial_complex& complex, SC::Vertex_id layer)
{
  Simplices top;
  for(SC::Simplex_handle s : complex.simplices(complex.dimension())) top.push_back(complex.simplex(s));
  std::printf("%s: %zu top simplices, %zu simplices\n", name, top.size(), complex.number_of_simplices());
  Measure a = run_in_child<Measure>([&] { return ours(top, layer); });
  print("ours", a);
#ifdef MR_WITH_GUDHI
  Measure g = run_in_child<Measure>([&] { return gudhi(top, layer); });
  print("GUDHI", g);
  std::printf("ratios GUDHI / ours: build %.2f  betti %.2f  persistence %.2f  peak memory %.2f\n", g.build / a.build,
              g.betti / a.betti, g.persistence / a.persistence, double(g.peak_kb) / double(a.peak_kb));
#else
  std::printf("GUDHI not found: no side-by-side numbers\n");
#endif
}

int main(int argc, char** argv)
{
  SC::Vertex_id n = argc > 3 ? SC::Vertex_id(std::atoi(argv[1])) : 500;
  SC::Vertex_id m = argc > 3 ? SC::Vertex_id(std::atoi(argv[2])) : 334;
  SC::Vertex_id l = argc > 3 ? SC::Vertex_id(std::atoi(argv[3])) : 33;
  compare(("torus, " + std::to_string(n) + " x " + std::to_string(m) + " grid").c_str(), SC::triangulated_torus(n, m), m);
  compare(("3-torus, " + std::to_string(l) + "^3 grid").c_str(), SC::triangulated_3_torus(l), l * l);
  return 0;
}
