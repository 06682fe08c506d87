// Z/2 Betti numbers and persistence of a fine triangulated torus, ours and
// GUDHI's (Simplex_tree + Persistent_cohomology over Z/2), each side in its
// own forked child so that its peak memory is its own.
//
// Usage: benchmark_homology [n m]   (a n x m grid torus has 6nm simplices; default 500 334)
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
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace SC = CGAL::Simplicial_complex_d;

namespace {

struct Measure
{
  double build = 0, betti = 0, persistence = 0;
  long peak_kb = 0;
  std::size_t simplices = 0;
  int b0 = -1, b1 = -1, b2 = -1;
  std::size_t bars = 0;
};

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

using Triangles = std::vector<std::array<SC::Vertex_id, 3>>;

// The height filtration: a triangle enters at its largest grid row.
double height(const std::array<SC::Vertex_id, 3>& t, SC::Vertex_id m)
{
  return double((std::max)({t[0], t[1], t[2]}) / m);
}

Measure ours(const Triangles& triangles, SC::Vertex_id m)
{
  Measure r;
  auto t = std::chrono::steady_clock::now();
  SC::Abstract_simplicial_complex c;
  for(const auto& tri : triangles) c.insert(tri);
  r.build = seconds_since(t);
  r.simplices = c.number_of_simplices();
  t = std::chrono::steady_clock::now();
  std::vector<std::size_t> b = SC::betti_numbers(c);
  r.betti = seconds_since(t);
  r.b0 = int(b[0]); r.b1 = int(b[1]); r.b2 = int(b[2]);
  t = std::chrono::steady_clock::now();
  SC::Filtration f;
  for(const auto& tri : triangles) f.insert(tri, height(tri, m));
  r.bars = SC::persistence_barcode(f).size();
  r.persistence = seconds_since(t);
  return r;
}

#ifdef MR_WITH_GUDHI
Measure gudhi(const Triangles& triangles, SC::Vertex_id m)
{
  using ST = Gudhi::Simplex_tree<>;
  using Field = Gudhi::persistent_cohomology::Field_Zp;
  Measure r;
  auto t = std::chrono::steady_clock::now();
  ST st;
  for(const auto& tri : triangles) st.insert_simplex_and_subfaces(tri, 0.);
  r.build = seconds_since(t);
  r.simplices = st.num_simplices();
  t = std::chrono::steady_clock::now();
  {
    // persistence_dim_max = true: otherwise the top dimension is skipped.
    Gudhi::persistent_cohomology::Persistent_cohomology<ST, Field> pcoh(st, true);
    pcoh.init_coefficients(2);
    pcoh.compute_persistent_cohomology();
    std::vector<int> b = pcoh.betti_numbers();
    r.b0 = b[0]; r.b1 = b[1]; r.b2 = b[2];
  }
  r.betti = seconds_since(t);
  t = std::chrono::steady_clock::now();
  ST filtered;
  for(const auto& tri : triangles) filtered.insert_simplex_and_subfaces(tri, height(tri, m));
  filtered.make_filtration_non_decreasing();
  Gudhi::persistent_cohomology::Persistent_cohomology<ST, Field> pcoh(filtered, true);
  pcoh.init_coefficients(2);
  pcoh.compute_persistent_cohomology();
  r.bars = pcoh.get_persistent_pairs().size();
  r.persistence = seconds_since(t);
  return r;
}
#endif

// Runs `side` in a child process; its peak resident memory is the child's alone.
Measure in_child(const std::function<Measure()>& side)
{
  int fd[2];
  if(pipe(fd) != 0) std::exit(1);
  pid_t pid = fork();
  if(pid == 0) {
    Measure r = side();
    rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    r.peak_kb = usage.ru_maxrss;
    if(write(fd[1], &r, sizeof r) != ssize_t(sizeof r)) _exit(1);
    _exit(0);
  }
  Measure r;
  if(read(fd[0], &r, sizeof r) != ssize_t(sizeof r)) std::exit(1);
  waitpid(pid, nullptr, 0);
  return r;
}

void print(const char* name, const Measure& r)
{
  std::printf("%-8s simplices %zu  build %.3f s  betti %.3f s (%d %d %d)  persistence %.3f s (%zu bars)  peak %.0f MB\n",
              name, r.simplices, r.build, r.betti, r.b0, r.b1, r.b2, r.persistence, r.bars, r.peak_kb / 1024.);
}

} // namespace

int main(int argc, char** argv)
{
  SC::Vertex_id n = argc > 2 ? SC::Vertex_id(std::atoi(argv[1])) : 500;
  SC::Vertex_id m = argc > 2 ? SC::Vertex_id(std::atoi(argv[2])) : 334;
  Triangles triangles;
  SC::Abstract_simplicial_complex torus = SC::triangulated_torus(n, m);
  for(SC::Simplex_handle s : torus.simplices(2)) {
    SC::Vertex_range v = torus.vertices(s);
    triangles.push_back({v[0], v[1], v[2]});
  }
  std::printf("torus %u x %u grid: %zu triangles\n", n, m, triangles.size());
  Measure a = in_child([&] { return ours(triangles, m); });
  print("ours", a);
#ifdef MR_WITH_GUDHI
  Measure g = in_child([&] { return gudhi(triangles, m); });
  print("GUDHI", g);
  std::printf("ratios GUDHI / ours: build %.2f  betti %.2f  persistence %.2f  peak memory %.2f\n", g.build / a.build,
              g.betti / a.betti, g.persistence / a.persistence, double(g.peak_kb) / double(a.peak_kb));
#else
  std::printf("GUDHI not found: no side-by-side numbers\n");
#endif
  return 0;
}
