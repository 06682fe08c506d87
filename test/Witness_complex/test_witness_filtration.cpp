// Witness filtrations (weak, Guibas-Oudot, strong; distances and squared
// distances) and the lazy witness filtration against their definitions by
// brute force over all landmarks; the distance-matrix model gives the same
// filtration; bad settings.
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Manifold_samples.h>

#include <gtest/gtest.h>
#include "../common/test_data.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;
using Simplex = std::vector<SC::Vertex_id>;
using Values = std::map<Simplex, double>;

namespace {

double measured(double d, WC::Relaxation_measure m) { return m == WC::Relaxation_measure::squared_distance ? d * d : d; }

// The value of `s` at witness `w` by the definition, over all landmarks.
double value_at(const WC::Euclidean_metric& metric, std::size_t w, const Simplex& s, const std::vector<std::size_t>& L,
                WC::Witness_condition c, WC::Relaxation_measure m)
{
  double far = 0, reference = INFINITY;
  for(SC::Vertex_id v : s) far = std::max(far, metric.distance(w, v));
  std::vector<double> all, outside;
  for(std::size_t l : L) {
    all.push_back(metric.distance(w, l));
    if(std::find(s.begin(), s.end(), SC::Vertex_id(l)) == s.end()) outside.push_back(all.back());
  }
  std::sort(all.begin(), all.end());
  if(c == WC::Witness_condition::weak) reference = outside.empty() ? INFINITY : *std::min_element(outside.begin(), outside.end());
  else if(c == WC::Witness_condition::guibas_oudot) reference = all[s.size() - 1];
  else reference = all[0];
  return std::isinf(reference) ? 0. : std::max(0., measured(far, m) - measured(reference, m));
}

// The value of `s` at witness `w` on power distances d(w, l)^2 - omega(l)^2
// (the weight of landmark `L[i]` is `omega[i]`), by the definition.
double power_value_at(const WC::Euclidean_metric& metric, std::size_t w, const Simplex& s, const std::vector<std::size_t>& L,
                      const std::vector<double>& omega, WC::Witness_condition c)
{
  double far = -INFINITY, reference = INFINITY;
  std::vector<double> all;
  for(std::size_t i = 0; i < L.size(); ++i) {
    const double power = std::pow(metric.distance(w, L[i]), 2) - omega[i] * omega[i];
    all.push_back(power);
    if(std::find(s.begin(), s.end(), SC::Vertex_id(L[i])) == s.end()) {
      if(c == WC::Witness_condition::weak) reference = std::min(reference, power);
    } else {
      far = std::max(far, power);
    }
  }
  std::sort(all.begin(), all.end());
  if(c == WC::Witness_condition::guibas_oudot) reference = all[s.size() - 1];
  return std::isinf(reference) ? 0. : std::max(0., far - reference);
}

// Every subset of `L` of at most `max_size` vertices.
void subsets(const std::vector<std::size_t>& L, std::size_t max_size, std::size_t from, Simplex& s, std::vector<Simplex>& out)
{
  if(!s.empty()) {
    out.push_back(s);
    std::sort(out.back().begin(), out.back().end());
  }
  if(s.size() == max_size) return;
  for(std::size_t i = from; i < L.size(); ++i) {
    s.push_back(SC::Vertex_id(L[i]));
    subsets(L, max_size, i + 1, s, out);
    s.pop_back();
  }
}

// Filtration values by the definition: the smallest witness value, raised to the faces'.
Values brute_force(const std::vector<Simplex>& all, const std::function<double(const Simplex&)>& own, double max_value)
{
  Values v;
  for(const Simplex& s : all) v[s] = own(s);  // by size: faces first
  for(const Simplex& s : all) {
    if(s.size() == 1) continue;
    for(std::size_t drop = 0; drop < s.size(); ++drop) {
      Simplex f(s);
      f.erase(f.begin() + std::ptrdiff_t(drop));
      std::sort(f.begin(), f.end());
      v[s] = std::max(v[s], v[f]);
    }
  }
  Values kept;
  for(const auto& e : v)
    if(e.second <= max_value) kept.insert(e);
  return kept;
}

Values values_of(const SC::Filtration& f)
{
  Values v;
  for(int d = 0; d <= f.complex().dimension(); ++d)
    for(SC::Simplex_handle s : f.complex().simplices(d)) {
      auto r = f.complex().vertices(s);
      v[Simplex(r.begin(), r.end())] = f.value(s);
    }
  return v;
}

void expect_same(const Values& got, const Values& expected, const std::string& what)
{
  for(const auto& e : expected) {
    auto it = got.find(e.first);
    ASSERT_TRUE(it != got.end()) << what << ": a simplex is missing, of " << e.first.size() << " vertices at " << e.second;
    ASSERT_NEAR(it->second, e.second, 1e-12) << what;
  }
  ASSERT_EQ(got.size(), expected.size()) << what;
}

struct Sample
{
  SC::Point_cloud_d points = SC::sample_torus_of_revolution(250, 2., 0.8, 21);
  std::vector<std::size_t> landmarks;
  std::vector<Simplex> all;
  Sample()
  {
    landmarks = WC::furthest_point_sampling(WC::Euclidean_metric(points), 18).landmarks;
    Simplex s;
    subsets(landmarks, 3, 0, s, all);
    std::stable_sort(all.begin(), all.end(), [](const Simplex& a, const Simplex& b) { return a.size() < b.size(); });
  }
};

} // namespace

TEST(WitnessFiltration, EveryConditionAndMeasureEqualsTheDefinition)
{
  const Sample sample;
  const WC::Euclidean_metric metric(sample.points);
  for(WC::Witness_condition c : {WC::Witness_condition::weak, WC::Witness_condition::guibas_oudot, WC::Witness_condition::strong})
    for(WC::Relaxation_measure m : {WC::Relaxation_measure::distance, WC::Relaxation_measure::squared_distance}) {
      const double max_value = m == WC::Relaxation_measure::distance ? 0.6 : 0.8;
      const std::string what = std::string(WC::condition_name(c)) + (m == WC::Relaxation_measure::distance ? ", nu" : ", alpha^2");
      auto own = [&](const Simplex& s) {
        double best = INFINITY;
        for(std::size_t w = 0; w < sample.points.size(); ++w)
          best = std::min(best, value_at(metric, w, s, sample.landmarks, c, m));
        return best;
      };
      const Values expected = brute_force(sample.all, own, max_value);
      ASSERT_GT(expected.size(), 60u) << what;  // edges and triangles, not only vertices
      expect_same(values_of(WC::witness_filtration(metric, sample.landmarks, 2, max_value, c, m)), expected, what);
    }
}

// The weighted filtration, weak and Guibas-Oudot, against its definition,
// with weights up to 0.45 times each landmark's spacing; at zero weights it
// is the witness filtration on squared distances.
TEST(WeightedWitnessFiltration, EqualsTheDefinition)
{
  const Sample sample;
  const WC::Euclidean_metric metric(sample.points);
  const std::vector<std::size_t>& L = sample.landmarks;
  std::vector<double> omega;
  for(std::size_t i = 0; i < L.size(); ++i) {
    double gap = INFINITY;
    for(std::size_t j = 0; j < L.size(); ++j)
      if(j != i) gap = std::min(gap, metric.distance(L[i], L[j]));
    omega.push_back(0.45 * gap * double((i * 7) % 10) / 9.);
  }
  for(WC::Witness_condition c : {WC::Witness_condition::weak, WC::Witness_condition::guibas_oudot}) {
    const std::string what = std::string("weighted, ") + WC::condition_name(c);
    auto own = [&](const Simplex& s) {
      double best = INFINITY;
      for(std::size_t w = 0; w < sample.points.size(); ++w) best = std::min(best, power_value_at(metric, w, s, L, omega, c));
      return best;
    };
    const Values expected = brute_force(sample.all, own, 0.8);
    ASSERT_GT(expected.size(), 60u) << what;
    expect_same(values_of(WC::weighted_witness_filtration(metric, L, omega, 2, 0.8, c)), expected, what);
    expect_same(values_of(WC::weighted_witness_filtration(metric, L, std::vector<double>(L.size(), 0.), 2, 0.8, c)),
                values_of(WC::witness_filtration(metric, L, 2, 0.8, c)), what + ", zero weights");
  }
  // Its Guibas-Oudot sublevel complexes are the weighted witness complexes.
  for(double nu : {0., 0.3}) {
    const SC::Filtration f = WC::weighted_witness_filtration(metric, L, omega, 3, nu, WC::Witness_condition::guibas_oudot);
    EXPECT_EQ(mr_test::simplex_set(f.sublevel_complex(nu)), mr_test::simplex_set(WC::weighted_witness_complex_of(metric, L, 2, omega, WC::parameters::relaxation(nu))))
        << "sublevel at " << nu;
  }
}

TEST(WitnessFiltration, AtZeroItIsTheWeakWitnessComplex)
{
  const Sample sample;
  const WC::Euclidean_metric metric(sample.points);
  const SC::Filtration f = WC::witness_filtration(metric, sample.landmarks, 2, 0.5);
  WC::Nearest_landmark_table<WC::Euclidean_metric> table(metric, 3);
  for(std::size_t l : sample.landmarks) table.insert(l);
  const SC::Abstract_simplicial_complex weak = WC::weak_witness_complex(table, 2), at_zero = f.sublevel_complex(0);
  EXPECT_EQ(at_zero.f_vector(), weak.f_vector());
  for(int d = 0; d <= weak.dimension(); ++d)
    for(SC::Simplex_handle s : weak.simplices(d)) EXPECT_TRUE(at_zero.find(weak.vertices(s)));
  EXPECT_GT(f.complex().number_of_simplices(), weak.number_of_simplices());
}

TEST(LazyWitnessFiltration, EqualsTheDefinitionForEveryNu)
{
  const Sample sample;
  const WC::Euclidean_metric metric(sample.points);
  for(int nu = 0; nu <= 2; ++nu) {
    const double max_value = 1.5 - 0.5 * nu;  // m_nu grows with nu
    std::map<Simplex, double> edge;
    for(const Simplex& s : sample.all) {
      if(s.size() != 2) continue;
      double best = INFINITY;
      for(std::size_t w = 0; w < sample.points.size(); ++w) {
        std::vector<double> d;
        for(std::size_t l : sample.landmarks) d.push_back(metric.distance(w, l));
        std::sort(d.begin(), d.end());
        const double m = nu == 0 ? 0. : d[std::size_t(nu) - 1];
        best = std::min(best, std::max(0., std::max(metric.distance(w, s[0]), metric.distance(w, s[1])) - m));
      }
      edge[s] = best;
    }
    auto own = [&](const Simplex& s) {
      if(s.size() == 1) return 0.;
      double v = 0;
      for(std::size_t a = 0; a < s.size(); ++a)
        for(std::size_t b = a + 1; b < s.size(); ++b) v = std::max(v, edge[{s[a], s[b]}]);
      return v;
    };
    const Values expected = brute_force(sample.all, own, max_value);
    ASSERT_GT(expected.size(), 60u);
    expect_same(values_of(WC::lazy_witness_filtration(metric, sample.landmarks, 2, nu, max_value)), expected,
                "lazy, nu = " + std::to_string(nu));
  }
}

TEST(WitnessFiltration, DistanceMatrixGivesTheEuclideanFiltration)
{
  const Sample sample;
  const WC::Euclidean_metric euclidean(sample.points);
  const std::size_t n = sample.points.size();
  std::vector<double> matrix(n * n);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j) matrix[i * n + j] = euclidean.distance(i, j);
  const WC::Distance_matrix_metric from_matrix(matrix);
  expect_same(values_of(WC::witness_filtration(from_matrix, sample.landmarks, 2, 0.5)),
              values_of(WC::witness_filtration(euclidean, sample.landmarks, 2, 0.5)), "weak");
  expect_same(values_of(WC::lazy_witness_filtration(from_matrix, sample.landmarks, 2, 1, 0.5)),
              values_of(WC::lazy_witness_filtration(euclidean, sample.landmarks, 2, 1, 0.5)), "lazy");
}

TEST(WitnessFiltration, BadSettings)
{
  const Sample sample;
  const WC::Euclidean_metric metric(sample.points);
  auto message = [](const std::function<void()>& f) {
    try { f(); } catch(const std::invalid_argument& e) { return std::string(e.what()); }
    return std::string("no exception");
  };
  EXPECT_EQ(message([&] { WC::witness_filtration(metric, sample.landmarks, 2, -0.5); }),
            "the relaxation must be at least 0, got -0.500000");
  EXPECT_EQ(message([&] { WC::witness_filtration(metric, sample.landmarks, -1, 0.5); }),
            "max_dimension must be at least 0, got -1");
  EXPECT_EQ(message([&] { WC::lazy_witness_filtration(metric, sample.landmarks, 2, 3, 0.5); }),
            "the lazy witness complex takes nu = 0, 1 or 2, got 3");
  EXPECT_EQ(message([&] { WC::witness_filtration(metric, {0, 250}, 2, 0.5); }), "landmark 250 is not a point");
  const std::vector<double> two{0.1, 0.2};
  EXPECT_EQ(message([&] { WC::weighted_witness_filtration(metric, {0, 1, 2}, two, 2, 0.5); }),
            "there must be one weight per landmark: 2 weights for 3 landmarks");
  EXPECT_EQ(message([&] { WC::weighted_witness_filtration(metric, {0, 1}, {0.1, -0.2}, 2, 0.5); }),
            "weights must be at least 0, got -0.200000");
  EXPECT_EQ(message([&] { WC::weighted_witness_filtration(metric, {0, 250}, two, 2, 0.5); }), "landmark 250 is not a point");
  EXPECT_EQ(message([&] { WC::weighted_witness_filtration(metric, {0, 1}, two, 2, -1.); }),
            "the relaxation must be at least 0, got -1.000000");
  EXPECT_EQ(message([&] { WC::weighted_witness_filtration(metric, {0, 1}, two, -1, 0.5); }),
            "max_dimension must be at least 0, got -1");
}
