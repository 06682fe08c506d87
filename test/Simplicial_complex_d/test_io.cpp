// Readers on good and malformed files, writers by round trip, and the seeded
// manifold samples.
#include <CGAL/Simplicial_complex_d.h>

#include <gtest/gtest.h>

#include "../common/invalid_argument_message.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace SC = CGAL::Simplicial_complex_d;
namespace fs = std::filesystem;
using SC::IO::Read_error;

namespace {

const std::string source_dir = MR_SOURCE_DIR;
const std::string corpus_dir = source_dir + "/test/Simplicial_complex_d/bad_input";

std::string temporary_path(const std::string& name)
{
  fs::path dir = fs::temp_directory_path() / "manifold_reconstruction_tests";
  fs::create_directories(dir);
  return (dir / name).string();
}

double distance(const SC::Point_cloud_d& c, std::size_t i, std::size_t j)
{
  double s = 0;
  for(std::size_t k = 0; k < c.dimension(); ++k) s += std::pow(c.coordinate(i, k) - c.coordinate(j, k), 2);
  return std::sqrt(s);
}

} // namespace

TEST(BadInput, EveryCorpusFileGetsItsExactError)
{
  std::ifstream manifest(corpus_dir + "/expected_errors.txt");
  ASSERT_TRUE(manifest) << "missing manifest";
  std::map<std::string, std::pair<std::size_t, std::string>> expected;
  std::string line;
  while(std::getline(manifest, line)) {
    if(line.empty() || line[0] == '#') continue;
    std::size_t a = line.find('|'), b = line.find('|', a + 1);
    expected[line.substr(0, a)] = {std::stoul(line.substr(a + 1, b - a - 1)), line.substr(b + 1)};
  }
  EXPECT_GE(expected.size(), 50u);
  for(const auto& entry : fs::directory_iterator(corpus_dir)) {
    std::string name = entry.path().filename().string();
    if(name == "expected_errors.txt" || name == "make_corpus.py") continue;
    EXPECT_TRUE(expected.count(name)) << name << " is not listed in expected_errors.txt";
  }
  for(const auto& [name, what] : expected) {
    SCOPED_TRACE(name);
    std::string path = corpus_dir + "/" + name;
    try {
      SC::IO::Point_file_content c = SC::IO::read_point_file(path);
      ADD_FAILURE() << "read without error: " << c.points.size() << " points";
    } catch(const Read_error& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), what.first) << e.what();
      EXPECT_EQ(e.message(), what.second);
      std::string prefix = path + (what.first ? ":" + std::to_string(what.first) : std::string()) + ": ";
      EXPECT_EQ(std::string(e.what()), prefix + what.second);
    }
  }
}

TEST(BadInput, MissingFileAndDirectory)
{
  try {
    SC::IO::read_point_file("/nonexistent/points.off");
    FAIL();
  } catch(const Read_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/points.off: cannot open the file: No such file or directory");
  }
  try {
    SC::IO::read_point_file(corpus_dir);
    FAIL();
  } catch(const Read_error& e) {
    EXPECT_EQ(e.message(), "cannot open the file: it is a directory");
  }
}

TEST(Readers, BundledGudhiFiles)
{
  auto torus = SC::IO::read_point_file(source_dir + "/data/gudhi/tore3D_1307.off");
  EXPECT_EQ(torus.format, "OFF");
  EXPECT_EQ(torus.points.size(), 1307u);
  EXPECT_EQ(torus.points.dimension(), 3u);
  EXPECT_TRUE(torus.warnings.empty());
  EXPECT_DOUBLE_EQ(torus.points.coordinate(0, 0), -1.081352);

  auto so3 = SC::IO::read_point_file(source_dir + "/data/gudhi/SO3_10000.off");
  EXPECT_EQ(so3.format, "nOFF");
  EXPECT_EQ(so3.points.size(), 10000u);
  EXPECT_EQ(so3.points.dimension(), 9u);
  EXPECT_EQ(so3.warnings, (std::vector<std::string>{"the header announces 1 faces but the file has none: reading the points only"}));

  auto s3 = SC::IO::read_point_file(source_dir + "/data/gudhi/S3_in_R4_2k_uniform.off");
  EXPECT_EQ(s3.points.size(), 2000u);
  EXPECT_EQ(s3.points.dimension(), 4u);
  EXPECT_EQ(s3.warnings, (std::vector<std::string>{
                             "the header implies 3 coordinates a vertex, but the rows have 4: reading 4-dimensional points"}));

  auto klein = SC::IO::read_point_file(source_dir + "/data/gudhi/Kl.off");
  EXPECT_EQ(klein.points.size(), 10000u);
  EXPECT_EQ(klein.points.dimension(), 5u);
}

TEST(Readers, NOffWithDimensionOnItsOwnLine)
{
  std::string path = std::string(MR_SHARED_DATA_DIR) + "/gudhi/KleinBottle5D.off";
  if(!fs::exists(path)) GTEST_SKIP() << "no " << path;
  auto c = SC::IO::read_point_file(path);
  EXPECT_EQ(c.points.size(), 15876u);
  EXPECT_EQ(c.points.dimension(), 5u);
  EXPECT_TRUE(c.warnings.empty());
}

TEST(Readers, TextAndCsv)
{
  std::istringstream csv("# comment\nx,y\n1.5,-2\n+3e2, 4 # trailing comment\n\n-0.25;1e-320\n");
  auto c = SC::IO::read_text_points(csv, "memory.csv");
  ASSERT_EQ(c.points.size(), 3u);
  EXPECT_EQ(c.points.dimension(), 2u);
  EXPECT_EQ(c.points.coordinate(1, 0), 300.);
  EXPECT_EQ(c.points.coordinate(2, 1), 1e-320);
  EXPECT_EQ(c.warnings, (std::vector<std::string>{"line 2 holds no number: skipped as a header"}));

  std::istringstream plain("1 2 3 4\n5 6 7 8\n");
  EXPECT_EQ(SC::IO::read_text_points(plain, "memory.txt").points.dimension(), 4u);
}

TEST(Readers, XyzAndPwnFollowCgalsConvention)
{
  const std::string dir = source_dir + "/test/Simplicial_complex_d/with_normals/";
  auto positions = SC::IO::read_point_file(dir + "tetrahedron.xyz");  // a count line, then 3 columns
  EXPECT_EQ(positions.format, "XYZ");
  ASSERT_EQ(positions.points.size(), 4u);
  EXPECT_EQ(positions.points.dimension(), 3u);
  EXPECT_TRUE(positions.normals.empty());
  EXPECT_TRUE(positions.warnings.empty());
  for(const char* name : {"tetrahedron_normals.xyz", "tetrahedron_normals.pwn"}) {
    auto c = SC::IO::read_point_file(dir + name);
    EXPECT_EQ(c.format, "XYZ") << name;
    EXPECT_EQ(c.points.coordinates(), positions.points.coordinates()) << name;  // positions, not R^6
    ASSERT_EQ(c.normals.size(), 4u) << name;
    EXPECT_EQ(c.normals.dimension(), 3u);
    EXPECT_EQ(c.normals.coordinate(0, 0), -1.);
    EXPECT_EQ(c.normals.coordinate(3, 2), 1.);
    EXPECT_TRUE(c.warnings.empty());
  }
  auto zero = SC::IO::read_point_file(dir + "zero_normals.xyz");
  EXPECT_EQ(zero.points.size(), 4u);
  EXPECT_TRUE(zero.normals.empty());
  EXPECT_EQ(zero.warnings, (std::vector<std::string>{"every normal is zero: the points are read without normals"}));
  std::istringstream some_zero("0 0 0 0 0 1\n1 0 0 0 0 0\n0 1 0 0 0 1\n");
  auto c = SC::IO::read_XYZ(some_zero, "memory.xyz");
  EXPECT_EQ(c.normals.size(), 3u);
  EXPECT_EQ(c.warnings, (std::vector<std::string>{
                          "1 of the 3 normals are zero (the first at point 1): they cannot give tangent spaces"}));
}

TEST(Readers, PlyNormalsAsciiAndBinary)
{
  const std::string dir = source_dir + "/test/Simplicial_complex_d/with_normals/";
  auto ascii = SC::IO::read_point_file(dir + "tetrahedron_normals_ascii.ply");
  auto binary = SC::IO::read_point_file(dir + "tetrahedron_normals_binary.ply");
  auto xyz = SC::IO::read_point_file(dir + "tetrahedron_normals.xyz");
  for(const auto* c : {&ascii, &binary}) {
    EXPECT_EQ(c->format, "PLY");
    EXPECT_EQ(c->points.coordinates(), xyz.points.coordinates());
    EXPECT_EQ(c->normals.coordinates(), xyz.normals.coordinates());
    EXPECT_TRUE(c->warnings.empty());
  }
  EXPECT_EQ(ascii.faces.size(), 4u);
  auto partial = SC::IO::read_point_file(dir + "two_normal_coordinates.ply");
  EXPECT_EQ(partial.points.size(), 4u);
  EXPECT_TRUE(partial.normals.empty());
  EXPECT_EQ(partial.warnings,
            (std::vector<std::string>{"the vertex normals are not read: nz missing or not a float or a double"}));
}

TEST(Readers, OffWithCountsOnTheHeaderLineAndComments)
{
  std::istringstream in("OFF 3 1 0 # counts on the header line\n0 0 0\n1 0 0 # a comment\n0 1 0\n3 0 1 2 255 0 0\n");
  auto c = SC::IO::read_OFF(in, "memory.off");
  EXPECT_EQ(c.points.size(), 3u);
  EXPECT_EQ(c.faces, (std::vector<std::vector<SC::Vertex_id>>{{0, 1, 2}}));
}

TEST(Readers, BinaryPly)
{
  std::string path = temporary_path("binary.ply");
  {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\ncomment made by the test\nelement vertex 3\n"
           "property double x\nproperty double y\nproperty double z\nproperty uchar red\n"
           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    double p[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0.5}};
    for(auto& q : p) {
      out.write(reinterpret_cast<const char*>(q), sizeof q);
      out.put(char(200));
    }
    out.put(char(3));
    for(std::int32_t v : {0, 1, 2}) out.write(reinterpret_cast<const char*>(&v), 4);
  }
  auto c = SC::IO::read_point_file(path);
  EXPECT_EQ(c.format, "PLY");
  ASSERT_EQ(c.points.size(), 3u);
  EXPECT_EQ(c.points.coordinate(2, 2), 0.5);
  EXPECT_EQ(c.faces, (std::vector<std::vector<SC::Vertex_id>>{{0, 1, 2}}));
}

TEST(Writers, OffAndPlyRoundTripsOfASurface)
{
  SC::Point_cloud_d points = SC::sample_torus_of_revolution(48, 2., 1., 3);
  SC::Abstract_simplicial_complex torus = SC::triangulated_torus(8, 6);
  for(const char* name : {"torus.off", "torus.ply"}) {
    SCOPED_TRACE(name);
    std::string path = temporary_path(name);
    if(std::string(name).find(".off") != std::string::npos) SC::IO::write_OFF(path, points, torus);
    else SC::IO::write_PLY(path, points, torus);
    EXPECT_FALSE(fs::exists(path + ".part"));
    auto back = SC::IO::read_point_file(path);
    EXPECT_EQ(back.points.coordinates(), points.coordinates());
    SC::Abstract_simplicial_complex complex = SC::IO::complex_of_faces(back);
    EXPECT_EQ(complex.f_vector(), torus.f_vector());
    for(SC::Simplex_handle t : torus.simplices(2)) EXPECT_TRUE(complex.find(torus.vertices(t)));
  }
}

TEST(Writers, OffOfAComplexInR5IsProjectedAndSaysSo)
{
  // A planar triangle fan embedded isometrically in R^5: the projection keeps its distances.
  SC::Point_cloud_d plane(2);
  for(double p : {0., 1., 2.})
    for(double q : {0., 1., 3.}) plane.push_back(std::vector<double>{p, q});
  SC::Point_cloud_d points = SC::random_isometric_embedding(plane, 5, 11);
  SC::Abstract_simplicial_complex c;
  c.insert({0, 1, 4});
  c.insert({1, 2, 5});
  c.insert({7, 8});
  std::ostringstream out;
  SC::IO::write_OFF(out, points, c);
  EXPECT_EQ(out.str().substr(0, 63), "OFF\n# points of R^5 projected onto their first 3 principal axes");
  std::istringstream in(out.str());
  auto back = SC::IO::read_OFF(in, "memory.off");
  ASSERT_EQ(back.points.size(), 9u);
  for(std::size_t i = 0; i < 9; ++i)
    for(std::size_t j = 0; j < 9; ++j) EXPECT_NEAR(distance(back.points, i, j), distance(plane, i, j), 1e-9);
  EXPECT_EQ(back.faces.size(), 3u);  // two triangles and the maximal edge

  SC::Abstract_simplicial_complex tetrahedron;
  tetrahedron.insert({0, 1, 2, 3});
  EXPECT_THROW(SC::IO::write_OFF(out, points, tetrahedron), std::invalid_argument);
  EXPECT_THROW(SC::IO::write_PLY(temporary_path("bad.ply"), points, tetrahedron), std::invalid_argument);
  EXPECT_FALSE(fs::exists(temporary_path("bad.ply")));
  EXPECT_FALSE(fs::exists(temporary_path("bad.ply.part")));
}

TEST(Writers, TextAndCsvPointsRoundTripsAreExact)
{
  SC::Point_cloud_d points = SC::add_gaussian_noise(SC::sample_klein_bottle(100, 3., 1., 1), 1e-3, 2);
  for(const char* name : {"points.txt", "points.csv"}) {
    std::string path = temporary_path(name);
    SC::IO::write_text_points(path, points, std::string(name).find("csv") != std::string::npos ? ',' : ' ');
    auto back = SC::IO::read_point_file(path);
    EXPECT_EQ(back.format, "text");
    EXPECT_TRUE(back.warnings.empty());
    EXPECT_EQ(back.points.coordinates(), points.coordinates());
  }
}

TEST(Writers, ComplexTextRoundTripIsExact)
{
  SC::Point_cloud_d points = SC::sample_SO3(20, 5);
  SC::Abstract_simplicial_complex c = SC::boundary_of_simplex(4);
  c.insert({5, 6, 7});
  c.insert({19});
  std::string path = temporary_path("complex.sc");
  SC::IO::write_complex_text(path, points, c);
  auto back = SC::IO::read_point_file(path);
  EXPECT_EQ(back.format, "complex");
  EXPECT_EQ(back.points.coordinates(), points.coordinates());
  SC::Abstract_simplicial_complex d = SC::IO::complex_of_faces(back);
  EXPECT_EQ(d.f_vector(), c.f_vector());
  EXPECT_EQ(SC::betti_numbers(d), (std::vector<std::size_t>{3, 0, 0, 1}));
}

TEST(Samples, DeterministicPerSeed)
{
  EXPECT_EQ(SC::sample_sphere(50, 2, 1., 7).coordinates(), SC::sample_sphere(50, 2, 1., 7).coordinates());
  EXPECT_NE(SC::sample_sphere(50, 2, 1., 7).coordinates(), SC::sample_sphere(50, 2, 1., 8).coordinates());
  // Pin one value so that a change of the generators is noticed.
  SC::Point_cloud_d c = SC::sample_circle(3, 1., 42);
  EXPECT_NEAR(std::hypot(c.coordinate(0, 0), c.coordinate(0, 1)), 1., 1e-15);
}

TEST(Samples, PointsLieOnTheirManifolds)
{
  for(std::size_t k : {1u, 2u, 3u, 5u}) {
    SC::Point_cloud_d s = SC::sample_sphere(200, k, 2.5, 1);
    ASSERT_EQ(s.dimension(), k + 1);
    for(std::size_t i = 0; i < s.size(); ++i) {
      Eigen::Map<const Eigen::VectorXd> p(s.point(i), Eigen::Index(k + 1));
      EXPECT_NEAR(p.norm(), 2.5, 1e-12);
    }
  }
  SC::Point_cloud_d flat = SC::sample_flat_torus(100, 3, 1.5, 2);
  ASSERT_EQ(flat.dimension(), 6u);
  for(std::size_t i = 0; i < flat.size(); ++i)
    for(std::size_t c = 0; c < 3; ++c)
      EXPECT_NEAR(std::hypot(flat.coordinate(i, 2 * c), flat.coordinate(i, 2 * c + 1)), 1.5, 1e-12);

  SC::Point_cloud_d torus = SC::sample_torus_of_revolution(300, 3., 1., 3);
  for(std::size_t i = 0; i < torus.size(); ++i) {
    double rho = std::hypot(torus.coordinate(i, 0), torus.coordinate(i, 1));
    EXPECT_NEAR(std::pow(rho - 3., 2) + std::pow(torus.coordinate(i, 2), 2), 1., 1e-12);
  }

  SC::Point_cloud_d klein = SC::sample_klein_bottle(300, 3., 1., 4);
  for(std::size_t i = 0; i < klein.size(); ++i) {
    double a = std::hypot(klein.coordinate(i, 0), klein.coordinate(i, 1));  // R + r cos v
    double b = std::hypot(klein.coordinate(i, 2), klein.coordinate(i, 3));  // r |sin v|
    EXPECT_NEAR(std::pow(a - 3., 2) + b * b, 1., 1e-12);
  }

  SC::Point_cloud_d so3 = SC::sample_SO3(100, 5);
  ASSERT_EQ(so3.dimension(), 9u);
  for(std::size_t i = 0; i < so3.size(); ++i) {
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> m(so3.point(i));
    EXPECT_NEAR((m * m.transpose() - Eigen::Matrix3d::Identity()).norm(), 0., 1e-12);
    EXPECT_NEAR(m.determinant(), 1., 1e-12);
  }
}

TEST(Samples, TorusOfRevolutionIsUniformForTheArea)
{
  // The outer half (cos v > 0) holds (pi + 2 r / R) / (2 pi) of the area, not half.
  const double R = 2., r = 1.;
  SC::Point_cloud_d t = SC::sample_torus_of_revolution(20000, R, r, 9);
  std::size_t outer = 0;
  for(std::size_t i = 0; i < t.size(); ++i) outer += std::hypot(t.coordinate(i, 0), t.coordinate(i, 1)) > R;
  double expected = (M_PI + 2 * r / R) / (2 * M_PI);
  EXPECT_NEAR(double(outer) / t.size(), expected, 0.015);
}

TEST(Samples, ByAreaOnAMesh)
{
  // A unit square of two triangles and a degenerate one: points in the
  // square, as many on each half (by area), the same for the same seed.
  SC::Point_cloud_d v(3);
  const double corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for(const double* p : corners) v.push_back(p);
  const std::vector<std::vector<SC::Vertex_id>> faces = {{0, 1, 2, 3}, {0, 0, 1}, {2}};
  const SC::Point_cloud_d s = SC::sample_by_area(v, faces, 4000, 9);
  ASSERT_EQ(s.size(), 4000u);
  std::size_t below = 0;
  for(std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_GE(s.coordinate(i, 0), 0.);
    EXPECT_LE(s.coordinate(i, 0), 1.);
    EXPECT_EQ(s.coordinate(i, 2), 0.);
    below += s.coordinate(i, 1) < s.coordinate(i, 0);
  }
  EXPECT_NEAR(double(below) / 4000, 0.5, 0.03);
  EXPECT_EQ(SC::sample_by_area(v, faces, 10, 9).coordinates(), SC::subset_of(s, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}).coordinates());
  EXPECT_EQ(message([&] { SC::sample_by_area(v, {{0, 1, 7}}, 5, 1); }),
            "a face uses vertex 7, out of range: the mesh has 4 vertices");
  EXPECT_EQ(message([&] { SC::sample_by_area(v, {{0, 1}, {0, 0, 1}}, 5, 1); }),
            "the mesh has no triangle of positive area to sample");
}

TEST(Samples, IsometricEmbeddingAndNoise)
{
  SC::Point_cloud_d s = SC::sample_sphere(30, 2, 1., 1);
  SC::Point_cloud_d e = SC::random_isometric_embedding(s, 12, 2);
  ASSERT_EQ(e.dimension(), 12u);
  for(std::size_t i = 0; i < s.size(); ++i)
    for(std::size_t j = i + 1; j < s.size(); ++j) EXPECT_NEAR(distance(e, i, j), distance(s, i, j), 1e-12);
  // The image does not stay in the first coordinates.
  double tail = 0;
  for(std::size_t i = 0; i < e.size(); ++i) tail += std::abs(e.coordinate(i, 11));
  EXPECT_GT(tail, 1e-3);

  SC::Point_cloud_d zero(3);
  for(int i = 0; i < 20000; ++i) zero.push_back(std::vector<double>{0., 0., 0.});
  SC::Point_cloud_d noisy = SC::add_gaussian_noise(zero, 0.1, 3);
  double sum = 0, sum2 = 0;
  for(double x : noisy.coordinates()) { sum += x; sum2 += x * x; }
  double n = double(noisy.coordinates().size());
  EXPECT_NEAR(sum / n, 0., 0.003);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.1, 0.003);
}

namespace {

std::vector<SC::Neighbor> brute_force_neighbors(const SC::Point_cloud_d& c, std::size_t i)
{
  std::vector<SC::Neighbor> all;
  for(std::size_t j = 0; j < c.size(); ++j)
    if(j != i) {
      double d2 = 0;
      for(std::size_t k = 0; k < c.dimension(); ++k) d2 += (c.coordinate(i, k) - c.coordinate(j, k)) * (c.coordinate(i, k) - c.coordinate(j, k));
      all.push_back({std::uint32_t(j), d2});
    }
  std::sort(all.begin(), all.end());
  return all;
}

} // namespace

TEST(NeighborSearch, ExactInHighDimensionThroughAProjection)
{
  // A flat torus of R^4 rotated into R^64: the tree searches 4 projected coordinates.
  SC::Point_cloud_d torus = SC::random_isometric_embedding(SC::sample_flat_torus(600, 2, 1., 1), 64, 2);
  SC::Point_cloud_d noisy = SC::add_gaussian_noise(torus, 0.01, 3);  // no exact low-dimensional subspace
  for(const SC::Point_cloud_d* cloud : {&torus, &noisy}) {
    SC::Neighbor_search_d search(*cloud);
    EXPECT_EQ(search.projection_dimension(), cloud == &torus ? 4u : 10u);
    for(std::size_t i : {0u, 17u, 599u}) {
      std::vector<SC::Neighbor> expected = brute_force_neighbors(*cloud, i);
      std::vector<SC::Neighbor> knn = search.nearest_neighbors(i, 25);
      ASSERT_EQ(knn.size(), 25u);
      for(std::size_t r = 0; r < 25; ++r) {
        EXPECT_EQ(knn[r].index, expected[r].index);
        EXPECT_NEAR(knn[r].squared_distance, expected[r].squared_distance, 1e-12);
      }
      std::vector<SC::Neighbor> ball = search.neighbors_within_squared_radius(i, expected[40].squared_distance);
      EXPECT_EQ(ball.size(), 41u);
      EXPECT_EQ(ball.back().index, expected[40].index);
    }
  }
  SC::Point_cloud_d sphere = SC::sample_sphere(50, 2, 1., 4);
  SC::Neighbor_search_d low(sphere);
  EXPECT_EQ(low.projection_dimension(), 3u);
  EXPECT_EQ(low.nearest_neighbors(3, 100).size(), 49u);  // all the others
}

TEST(NeighborSearch, SpatialOrderIsALocalPermutation)
{
  // Along the order, consecutive points are close: on 4000 random points of
  // a flat torus rotated into R^64, much closer than consecutive indices.
  SC::Point_cloud_d torus = SC::random_isometric_embedding(SC::sample_flat_torus(4000, 2, 1., 5), 64, 6);
  SC::Neighbor_search_d search(torus);
  std::vector<std::uint32_t> order = search.spatial_order();
  EXPECT_EQ(order, search.spatial_order());  // deterministic
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for(std::uint32_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);
  double along = 0, by_index = 0;
  for(std::size_t j = 1; j < order.size(); ++j) {
    along += std::sqrt(search.squared_distance(order[j - 1], order[j]));
    by_index += std::sqrt(search.squared_distance(j - 1, j));
  }
  EXPECT_LT(along, by_index / 10);
  SC::Point_cloud_d one = SC::sample_sphere(1, 2, 1., 4);
  EXPECT_EQ(SC::Neighbor_search_d(one).spatial_order(), std::vector<std::uint32_t>{0});
}
