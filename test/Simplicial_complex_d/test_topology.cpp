// The core complex, Z/2 homology, persistence, stars and links, and the
// manifold checks on hand-built triangulations and broken ones.
#include <CGAL/Simplicial_complex_d.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <tuple>

namespace SC = CGAL::Simplicial_complex_d;
using Complex = SC::Abstract_simplicial_complex;
using Betti = std::vector<std::size_t>;

namespace {

Complex from_triangles(const std::vector<std::vector<SC::Vertex_id>>& triangles)
{
  Complex c;
  for(const auto& t : triangles) c.insert(t);
  return c;
}

Complex octahedron()
{
  // Vertices 0/1, 2/3, 4/5 are antipodal.
  Complex c;
  for(SC::Vertex_id a : {0, 1})
    for(SC::Vertex_id b : {2, 3})
      for(SC::Vertex_id d : {4, 5}) c.insert({a, b, d});
  return c;
}

Complex torus_7_vertices()  // Moebius-Csaszar torus
{
  Complex c;
  for(SC::Vertex_id i = 0; i < 7; ++i) {
    c.insert({i, (i + 1) % 7, (i + 3) % 7});
    c.insert({i, (i + 2) % 7, (i + 3) % 7});
  }
  return c;
}

Complex projective_plane_6_vertices()
{
  return from_triangles({{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1},
                         {1, 2, 4}, {2, 3, 5}, {3, 4, 1}, {4, 5, 2}, {5, 1, 3}});
}

Complex circle(SC::Vertex_id n)
{
  Complex c;
  for(SC::Vertex_id i = 0; i < n; ++i) c.insert({i, (i + 1) % n});
  return c;
}

// The 6 x 6 grid torus with vertices (0,0) and (3,3) identified.
Complex pinched_torus()
{
  Complex grid = SC::triangulated_torus(6, 6), c;
  const SC::Vertex_id a = 0, b = 3 * 6 + 3;
  for(SC::Simplex_handle t : grid.simplices(2)) {
    std::vector<SC::Vertex_id> v = grid.simplex(t);
    for(auto& x : v) if(x == b) x = a;
    c.insert(v);
  }
  return c;
}

} // namespace

TEST(AbstractSimplicialComplex, InsertsAllFacesOnce)
{
  Complex c;
  c.insert({3, 1, 2, 1});  // order and repetitions do not matter
  EXPECT_EQ(c.dimension(), 2);
  EXPECT_EQ(c.f_vector(), (std::vector<std::size_t>{3, 3, 1}));
  c.insert({1, 2});
  c.insert({2, 3, 4});
  EXPECT_EQ(c.f_vector(), (std::vector<std::size_t>{4, 5, 2}));
  EXPECT_TRUE(c.find({2, 1}).has_value());
  EXPECT_FALSE(c.find({1, 4}).has_value());
  auto t = c.find({4, 3, 2});
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(c.simplex(*t), (Complex::Simplex{2, 3, 4}));
  EXPECT_EQ(c.euler_characteristic(), 1);
  std::vector<SC::Simplex_handle> facets;
  c.facets(*t, std::back_inserter(facets));
  ASSERT_EQ(facets.size(), 3u);
  EXPECT_EQ(c.simplex(facets[0]), (Complex::Simplex{3, 4}));
  EXPECT_EQ(c.simplex(facets[2]), (Complex::Simplex{2, 3}));
}

TEST(AbstractSimplicialComplex, MaximalSimplices)
{
  Complex c;
  c.insert({0, 1, 2});
  c.insert({2, 3});
  c.insert({7});
  std::vector<Complex::Simplex> maximal;
  for(auto s : c.maximal_simplices()) maximal.push_back(c.simplex(s));
  EXPECT_EQ(maximal, (std::vector<Complex::Simplex>{{7}, {2, 3}, {0, 1, 2}}));
}

// The k-skeleton keeps the simplices of dimension at most k.
TEST(AbstractSimplicialComplex, Skeleton)
{
  SC::Abstract_simplicial_complex c;
  c.insert({0, 1, 2, 3});
  c.insert({3, 4});
  EXPECT_EQ(SC::skeleton(c, 1).f_vector(), (std::vector<std::size_t>{5, 7}));
  EXPECT_EQ(SC::skeleton(c, 2).f_vector(), (std::vector<std::size_t>{5, 7, 4}));
  EXPECT_EQ(SC::skeleton(c, 5).f_vector(), c.f_vector());
  EXPECT_EQ(SC::skeleton(c, 0).number_of_simplices(), 5u);
}

TEST(AbstractSimplicialComplex, MillionSimplicesStayCompact)
{
  Complex c = SC::triangulated_torus(500, 334);
  EXPECT_EQ(c.number_of_simplices(), 6u * 500 * 334);
  EXPECT_EQ(c.euler_characteristic(), 0);
  // Vertex arrays plus hash slots: well under 40 bytes a simplex.
  EXPECT_LT(c.memory_bytes(), 40u * c.number_of_simplices());
}

TEST(CofaceIndex, StarAndLink)
{
  Complex c = octahedron();
  SC::Coface_index index(c);
  auto v0 = *c.find({0});
  EXPECT_EQ(index.star(v0).size(), 1u + 4 + 4);  // the vertex, 4 edges, 4 triangles
  Complex link = index.link(v0);
  EXPECT_EQ(link.f_vector(), (std::vector<std::size_t>{4, 4}));
  EXPECT_TRUE(link.find({2, 4}).has_value());
  EXPECT_FALSE(link.find({2, 3}).has_value());
  EXPECT_EQ(SC::betti_numbers(link), (Betti{1, 1}));
  Complex edge_link = index.link(*c.find({0, 2}));
  EXPECT_EQ(edge_link.f_vector(), (std::vector<std::size_t>{2}));
  EXPECT_EQ(index.link(*c.find({0, 2, 4})).number_of_simplices(), 0u);
}

// Vertex ids far apart (no array of positions by id: the hash table instead)
// give the same stars and links as dense ones.
TEST(CofaceIndex, SparseVertexIds)
{
  Complex dense = octahedron(), sparse;
  const SC::Vertex_id big = 3000000000u;
  for(SC::Simplex_handle t : dense.simplices(2)) {
    std::vector<SC::Vertex_id> v = dense.simplex(t);
    for(SC::Vertex_id& x : v) x = big + 7 * x;
    sparse.insert(v);
  }
  const SC::Coface_index a(dense), b(sparse);
  for(SC::Simplex_handle v : dense.simplices(0)) {
    const SC::Vertex_id id = dense.vertices(v)[0];
    const SC::Simplex_handle w = *sparse.find({big + 7 * id});
    EXPECT_EQ(a.degree_of_vertex(id), b.degree_of_vertex(big + 7 * id));
    EXPECT_EQ(a.link(v).f_vector(), b.link(w).f_vector());
  }
  EXPECT_TRUE(SC::check_combinatorial_manifold(sparse, 2).passed);
}

TEST(Homology, HandBuiltTriangulations)
{
  EXPECT_EQ(SC::betti_numbers(circle(5)), (Betti{1, 1}));
  EXPECT_EQ(SC::betti_numbers(octahedron()), (Betti{1, 0, 1}));
  EXPECT_EQ(SC::betti_numbers(torus_7_vertices()), (Betti{1, 2, 1}));
  EXPECT_EQ(SC::betti_numbers(SC::triangulated_klein_bottle(4, 4)), (Betti{1, 2, 1}));
  EXPECT_EQ(SC::betti_numbers(projective_plane_6_vertices()), (Betti{1, 1, 1}));
  EXPECT_EQ(SC::betti_numbers(SC::boundary_of_simplex(4)), (Betti{1, 0, 0, 1}));
  EXPECT_EQ(SC::betti_numbers(pinched_torus()), (Betti{1, 3, 1}));
  EXPECT_EQ(projective_plane_6_vertices().euler_characteristic(), 1);
  EXPECT_EQ(torus_7_vertices().f_vector(), (std::vector<std::size_t>{7, 21, 14}));
}

TEST(Homology, DisjointPiecesAndFullSimplex)
{
  Complex c = circle(4);
  c.insert({10, 11, 12, 13});  // a solid tetrahedron: contractible
  c.insert({20});
  EXPECT_EQ(SC::betti_numbers(c), (Betti{3, 1, 0, 0}));
  EXPECT_TRUE(SC::betti_numbers(Complex()).empty());
}

TEST(Homology, ThreeTorus)
{
  Complex c = SC::triangulated_3_torus(4);
  EXPECT_EQ(c.f_vector(), (std::vector<std::size_t>{64, 7 * 64, 12 * 64, 6 * 64}));
  EXPECT_EQ(SC::betti_numbers(c), (Betti{1, 3, 3, 1}));
  SC::Manifold_report r = SC::manifold_report(c, 3);
  EXPECT_TRUE(r.is_manifold()) << r.combinatorial_manifold.reason;
  EXPECT_TRUE(r.orientable.passed);
}

TEST(Homology, FineTorusOfAMillionSimplices)
{
  Complex c = SC::triangulated_torus(500, 334);
  EXPECT_EQ(SC::betti_numbers(c), (Betti{1, 2, 1}));
}

TEST(Persistence, TriangleFilledLate)
{
  SC::Filtration f;
  f.insert({0}, 0.);
  f.insert({1}, 1.);
  f.insert({2}, 2.);
  f.insert({0, 1}, 3.);
  f.insert({1, 2}, 4.5);
  f.insert({0, 2}, 5.);
  f.insert({0, 1, 2}, 7.);
  auto bars = SC::persistence_barcode(f);
  ASSERT_EQ(bars.size(), 4u);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(bars[0].dimension, 0); EXPECT_EQ(bars[0].birth, 0.); EXPECT_EQ(bars[0].death, inf);
  EXPECT_EQ(bars[1].dimension, 0); EXPECT_EQ(bars[1].birth, 2.); EXPECT_EQ(bars[1].death, 4.5);
  EXPECT_EQ(bars[2].dimension, 0); EXPECT_EQ(bars[2].birth, 1.); EXPECT_EQ(bars[2].death, 3.);
  EXPECT_EQ(bars[3].dimension, 1); EXPECT_EQ(bars[3].birth, 5.); EXPECT_EQ(bars[3].death, 7.);
}

TEST(Persistence, FacesAreLoweredToTheirCofaces)
{
  SC::Filtration f;
  f.insert({0, 1}, 5.);
  f.insert({0}, 9.);   // later insertion of a face with a larger value keeps 5
  f.insert({0, 1, 2}, 2.);  // lowers every face to 2
  EXPECT_EQ(f.value(*f.complex().find({0})), 2.);
  EXPECT_EQ(f.value(*f.complex().find({0, 1})), 2.);
  EXPECT_THROW(f.insert({3}, std::nan("")), std::invalid_argument);
}

TEST(Persistence, EssentialClassesAreTheBettiNumbers)
{
  // A torus filtered by the first grid coordinate: its essential bars are its homology.
  Complex torus = SC::triangulated_torus(30, 20);
  SC::Filtration f;
  for(SC::Simplex_handle t : torus.simplices(2)) {
    double value = 0;
    for(SC::Vertex_id v : torus.vertices(t)) value = std::max(value, double(v / 20));
    f.insert(torus.vertices(t), value);
  }
  Betti essential(3, 0);
  std::size_t finite = 0;
  for(const auto& bar : SC::persistence_barcode(f)) {
    if(std::isinf(bar.death)) ++essential[bar.dimension];
    else { ++finite; EXPECT_GT(bar.death, bar.birth); }
  }
  EXPECT_EQ(essential, (Betti{1, 2, 1}));
  EXPECT_EQ(finite, 0u);  // the sweep by rows only creates classes that never die early
}

namespace {

// Textbook reduction (no clearing, no union-find) as the reference.
std::vector<std::tuple<int, double, double>> naive_barcode(const SC::Filtration& f)
{
  const Complex& c = f.complex();
  std::vector<SC::Simplex_handle> order = f.ordered_simplices();
  std::map<std::pair<int, std::uint32_t>, std::size_t> position;
  for(std::size_t j = 0; j < order.size(); ++j) position[{order[j].dimension, order[j].index}] = j;
  std::vector<std::vector<std::size_t>> columns(order.size());
  std::vector<long> low_owner(order.size(), -1);
  std::vector<std::tuple<int, double, double>> bars;
  std::vector<bool> paired(order.size(), false);
  for(std::size_t j = 0; j < order.size(); ++j) {
    std::vector<SC::Simplex_handle> facets;
    c.facets(order[j], std::back_inserter(facets));
    for(auto g : facets) columns[j].push_back(position[{g.dimension, g.index}]);
    std::sort(columns[j].begin(), columns[j].end());
    while(!columns[j].empty() && low_owner[columns[j].back()] >= 0) {
      std::vector<std::size_t> sum;
      const auto& other = columns[low_owner[columns[j].back()]];
      std::set_symmetric_difference(columns[j].begin(), columns[j].end(), other.begin(), other.end(),
                                    std::back_inserter(sum));
      columns[j] = sum;
    }
    if(!columns[j].empty()) {
      std::size_t i = columns[j].back();
      low_owner[i] = long(j);
      paired[i] = paired[j] = true;
      bars.emplace_back(order[i].dimension, f.value(order[i]), f.value(order[j]));
    }
  }
  for(std::size_t j = 0; j < order.size(); ++j)
    if(!paired[j]) bars.emplace_back(order[j].dimension, f.value(order[j]), std::numeric_limits<double>::infinity());
  std::sort(bars.begin(), bars.end());
  return bars;
}

SC::Filtration random_filtration(const Complex& c, unsigned seed)
{
  std::mt19937 random(seed);
  SC::Filtration f;
  for(int d = 0; d <= c.dimension(); ++d)
    for(SC::Simplex_handle s : c.simplices(d)) f.insert(c.vertices(s), double(random() % 7));
  return f;
}

} // namespace

TEST(Persistence, AgreesWithTheTextbookReduction)
{
  // Pseudo-manifolds (the top pairs come from the dual union-find), with and
  // without boundary, and complexes where it does not apply.
  Complex disk;
  for(SC::Vertex_id i = 0; i < 6; ++i) disk.insert({6, i, (i + 1) % 6});
  Complex book = from_triangles({{0, 1, 2}, {0, 1, 3}, {0, 1, 4}, {2, 3, 4}});
  Complex mixed = circle(5);
  mixed.insert({10, 11, 12, 13});
  std::vector<Complex> complexes = {SC::triangulated_torus(5, 4), projective_plane_6_vertices(), disk, book,
                                    SC::boundary_of_simplex(4), pinched_torus(), mixed,
                                    SC::triangulated_klein_bottle(3, 4)};
  for(std::size_t i = 0; i < complexes.size(); ++i)
    for(unsigned seed = 0; seed < 5; ++seed) {
      SCOPED_TRACE("complex " + std::to_string(i) + ", seed " + std::to_string(seed));
      SC::Filtration f = random_filtration(complexes[i], seed);
      std::vector<std::tuple<int, double, double>> ours;
      for(const auto& bar : SC::persistence_barcode(f, -1.)) ours.emplace_back(bar.dimension, bar.birth, bar.death);
      std::sort(ours.begin(), ours.end());
      EXPECT_EQ(ours, naive_barcode(f));
    }
}

TEST(ManifoldChecks, ClosedManifolds)
{
  struct Case { const char* name; Complex c; int k; bool orientable; };
  std::vector<Case> cases = {{"circle", circle(6), 1, true},
                             {"octahedron", octahedron(), 2, true},
                             {"7-vertex torus", torus_7_vertices(), 2, true},
                             {"Klein bottle", SC::triangulated_klein_bottle(5, 4), 2, false},
                             {"RP2", projective_plane_6_vertices(), 2, false},
                             {"3-sphere", SC::boundary_of_simplex(4), 3, true}};
  for(const Case& t : cases) {
    SCOPED_TRACE(t.name);
    SC::Manifold_report r = SC::manifold_report(t.c, t.k);
    EXPECT_TRUE(r.pure.passed);
    EXPECT_TRUE(r.pseudomanifold.passed);
    EXPECT_TRUE(r.pseudomanifold.boundary_facets.empty());
    EXPECT_TRUE(r.combinatorial_manifold.passed) << r.combinatorial_manifold.reason;
    EXPECT_EQ(r.orientable.passed, t.orientable) << r.orientable.reason;
    EXPECT_EQ(r.connected_components, 1u);
    EXPECT_TRUE(r.is_manifold());
  }
}

TEST(ManifoldChecks, PinchedTorusFailsAtThePinch)
{
  Complex c = pinched_torus();
  EXPECT_TRUE(SC::check_pseudomanifold(c, 2).passed);
  SC::Check_result r = SC::check_combinatorial_manifold(c, 2);
  EXPECT_FALSE(r.passed);
  ASSERT_EQ(r.failing_simplices.size(), 1u);
  EXPECT_EQ(r.failing_simplices[0], (Complex::Simplex{0}));
  EXPECT_EQ(r.reason, "the link of vertex 0 has 2 connected components, not a 1-sphere or 1-ball");
}

TEST(ManifoldChecks, TwoTrianglesSharingAVertex)
{
  Complex c = from_triangles({{0, 1, 2}, {0, 3, 4}});
  SC::Check_result pm = SC::check_pseudomanifold(c, 2);
  EXPECT_TRUE(pm.passed);
  EXPECT_EQ(pm.boundary_facets.size(), 6u);
  SC::Check_result r = SC::check_combinatorial_manifold(c, 2);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.failing_simplices, (std::vector<Complex::Simplex>{{0}}));
  EXPECT_EQ(SC::connected_components(c).count, 1u);
}

TEST(ManifoldChecks, ThreeTrianglesOnAnEdgeAndImpurity)
{
  Complex c = from_triangles({{0, 1, 2}, {0, 1, 3}, {0, 1, 4}});
  SC::Check_result r = SC::check_pseudomanifold(c, 2);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.failing_simplices, (std::vector<Complex::Simplex>{{0, 1}}));
  EXPECT_EQ(r.reason, "simplex [0 1] is a face of 3 simplices of dimension 2");

  c.insert({5, 6});
  SC::Check_result pure = SC::check_pure(c, 2);
  EXPECT_FALSE(pure.passed);
  EXPECT_EQ(pure.failing_simplices, (std::vector<Complex::Simplex>{{5, 6}}));
  EXPECT_EQ(pure.reason, "maximal simplex [5 6] has dimension 1, not 2");
  EXPECT_EQ(SC::connected_components(c).count, 2u);
}

TEST(ManifoldChecks, DiskHasBoundaryAndMoebiusBandIsNotOrientable)
{
  // A disk: the cone over a hexagon.
  Complex disk;
  for(SC::Vertex_id i = 0; i < 6; ++i) disk.insert({6, i, (i + 1) % 6});
  SC::Manifold_report r = SC::manifold_report(disk, 2);
  EXPECT_TRUE(r.is_manifold());
  EXPECT_TRUE(r.has_boundary());
  EXPECT_EQ(r.pseudomanifold.boundary_facets.size(), 6u);
  EXPECT_TRUE(r.orientable.passed);

  // Moebius band: a strip of 5 triangles, its ends glued with a twist.
  Complex band = from_triangles({{0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {3, 4, 0}, {4, 0, 1}});
  SC::Manifold_report m = SC::manifold_report(band, 2);
  EXPECT_TRUE(m.is_manifold()) << m.combinatorial_manifold.reason;
  EXPECT_FALSE(m.orientable.passed);
  EXPECT_EQ(m.betti_numbers, (Betti{1, 1, 0}));
}

// For k = 2 the links are first tested by a shortcut that reads the star
// (link_is_cycle_or_path); it must accept exactly what the general test does.
TEST(ManifoldChecks, LinkShortcutAgreesWithTheGeneralTestOnRandomComplexes)
{
  std::mt19937 random(7);
  std::size_t accepted = 0, refused = 0;
  for(int trial = 0; trial < 3000; ++trial) {
    const SC::Vertex_id n = 5 + random() % 4;
    Complex c;
    const int triangles = 1 + int(random() % 12);
    for(int t = 0; t < triangles; ++t) {
      SC::Vertex_id a = random() % n, b = random() % n, d = random() % n;
      if(a != b && b != d && a != d) c.insert({a, b, d});
    }
    if(c.dimension() != 2) continue;
    const SC::Coface_index index(c);
    for(SC::Simplex_handle v : c.simplices(0)) {
      const bool general = SC::internal::why_not_sphere_or_ball(index.link(v), 1).empty();
      EXPECT_EQ(SC::internal::link_is_cycle_or_path(c, index, v), general) << "trial " << trial;
      (general ? accepted : refused) += 1;
    }
  }
  EXPECT_GT(accepted, 1000u);  // both outcomes are well exercised
  EXPECT_GT(refused, 1000u);
}

TEST(ManifoldChecks, ParallelReportIsTheSequentialOne)
{
#ifdef CGAL_LINKED_WITH_TBB
  // A torus with a pinch (two vertices identified) and a fin, so that every
  // check has failures to record, in a complex of several blocks of vertices.
  Complex c = SC::triangulated_torus(200, 150);
  c.insert({0, 15075, 40000});
  c.insert({0, 7, 7000});
  for(Complex::Simplex t : {Complex::Simplex{1, 2, 100}, Complex::Simplex{1, 2, 101}}) c.insert(t);
  const SC::Manifold_report a = SC::manifold_report(c, 2), b = SC::manifold_report<CGAL::Parallel_tag>(c, 2);
  EXPECT_FALSE(a.is_manifold());
  EXPECT_FALSE(a.combinatorial_manifold.failing_simplices.empty());
  EXPECT_EQ(a.betti_numbers, b.betti_numbers);
  EXPECT_EQ(a.connected_components, b.connected_components);
  for(auto [x, y] : {std::pair{&a.pure, &b.pure}, {&a.pseudomanifold, &b.pseudomanifold},
                     {&a.combinatorial_manifold, &b.combinatorial_manifold}, {&a.orientable, &b.orientable}}) {
    EXPECT_EQ(x->passed, y->passed);
    EXPECT_EQ(x->reason, y->reason);
    EXPECT_EQ(x->failing_simplices, y->failing_simplices);
    EXPECT_EQ(x->boundary_facets, y->boundary_facets);
  }
  EXPECT_EQ(a.boundary_betti_numbers, b.boundary_betti_numbers);
#else
  GTEST_SKIP() << "needs TBB";
#endif
}

TEST(ManifoldChecks, ThreeDimensionalFailures)
{
  // The suspension of a torus: a 3-pseudo-manifold whose two apexes have a torus as link.
  Complex suspension;
  Complex torus = torus_7_vertices();
  for(SC::Simplex_handle t : torus.simplices(2))
    for(SC::Vertex_id apex : {100u, 101u}) {
      std::vector<SC::Vertex_id> v = torus.simplex(t);
      v.push_back(apex);
      suspension.insert(v);
    }
  EXPECT_TRUE(SC::check_pseudomanifold(suspension, 3).passed);
  SC::Check_result r = SC::check_combinatorial_manifold(suspension, 3);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.failing_simplices, (std::vector<Complex::Simplex>{{100}, {101}}));
  EXPECT_EQ(r.reason, "the link of vertex 100 has Betti number b1 = 2, not a 2-sphere");
  EXPECT_EQ(SC::betti_numbers(suspension), (Betti{1, 0, 2, 1}));

  // Two 3-spheres sharing one vertex.
  Complex sphere = SC::boundary_of_simplex(4), wedge = sphere;
  for(SC::Simplex_handle t : sphere.simplices(3)) {
    std::vector<SC::Vertex_id> v = sphere.simplex(t);
    for(auto& x : v) if(x != 0) x += 10;
    wedge.insert(v);
  }
  SC::Check_result w = SC::check_combinatorial_manifold(wedge, 3);
  EXPECT_EQ(w.failing_simplices, (std::vector<Complex::Simplex>{{0}}));
  EXPECT_EQ(SC::betti_numbers(wedge), (Betti{1, 0, 0, 2}));
}
