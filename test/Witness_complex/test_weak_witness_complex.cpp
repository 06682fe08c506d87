// Nearest-landmark lists kept up to date as landmarks are inserted, against
// lists recomputed from scratch; the weak witness complex against its
// definition by brute force, and on a sampled circle.
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Simplicial_complex_d/Manifold_samples.h>
#include <CGAL/Simplicial_complex_d/internal/Random_source.h>

#include <gtest/gtest.h>
#include "../common/test_data.h"

#include <algorithm>
#include <set>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;

namespace {

// The complex of the definition, up to dimension 2: the subsets of the
// landmarks L (as bit masks) all of whose faces are witnessed.
template <class Witnessed>
std::set<std::vector<SC::Vertex_id>> complex_by_definition(const std::vector<std::size_t>& L, const Witnessed& witnessed)
{
  const unsigned m = unsigned(L.size());
  std::vector<char> is_witnessed(1u << m, 0);
  for(unsigned mask = 1; mask < (1u << m); ++mask)
    if(__builtin_popcount(mask) <= 3) is_witnessed[mask] = witnessed(mask);
  std::set<std::vector<SC::Vertex_id>> out;
  for(unsigned mask = 1; mask < (1u << m); ++mask) {
    if(__builtin_popcount(mask) > 3) continue;
    bool all_faces = true;  // every non-empty sub-mask
    for(unsigned f = mask; f && all_faces; f = (f - 1) & mask) all_faces = is_witnessed[f];
    if(!all_faces) continue;
    std::vector<SC::Vertex_id> v;
    for(unsigned i = 0; i < m; ++i)
      if(mask & (1u << i)) v.push_back(SC::Vertex_id(L[i]));
    std::sort(v.begin(), v.end());
    out.insert(v);
  }
  return out;
}

} // namespace

TEST(NearestLandmarks, IncrementalListsEqualListsFromScratch)
{
  SC::internal::Random_source random(11);
  for(int trial = 0; trial < 5; ++trial) {
    const SC::Point_cloud_d points = SC::sample_sphere(400, 2, 1., 100 + trial);
    const WC::Euclidean_metric metric(points);
    const std::size_t size = 1 + std::size_t(random.uniform() * 6);
    // Landmarks in a random order.
    std::vector<std::size_t> order(points.size());
    for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    for(std::size_t i = 0; i < 60; ++i) std::swap(order[i], order[i + std::size_t(random.uniform() * double(order.size() - i))]);
    WC::Nearest_landmark_table<WC::Euclidean_metric> table(metric, size);
    for(std::size_t l = 0; l < 60; ++l) {
      const std::size_t touched = table.insert(order[l]);
      std::size_t expected_touched = 0;
      for(std::size_t w = 0; w < points.size(); ++w) {
        std::vector<WC::Landmark_distance> all;
        for(std::size_t j = 0; j <= l; ++j) all.push_back({std::uint32_t(j), metric.distance(w, order[j])});
        std::sort(all.begin(), all.end());
        all.resize(std::min(all.size(), size));
        ASSERT_EQ(table.nearest(w), all) << "trial " << trial << ", landmark " << l << ", witness " << w;
        expected_touched += std::find_if(all.begin(), all.end(), [&](const WC::Landmark_distance& e) {
                              return e.landmark == l;
                            }) != all.end();
      }
      ASSERT_EQ(touched, expected_touched);  // exactly the witnesses whose list the new landmark enters
    }
  }
}

TEST(WeakWitnessComplex, EqualsTheDefinitionByBruteForce)
{
  const SC::Point_cloud_d points = SC::sample_torus_of_revolution(300, 2., 0.8, 6);
  const WC::Euclidean_metric metric(points);
  const WC::Landmark_sequence landmarks = WC::random_landmarks(metric, 14, 3);
  WC::Nearest_landmark_table<WC::Euclidean_metric> table(metric, 3);
  for(std::size_t l : landmarks.landmarks) table.insert(l);
  const SC::Abstract_simplicial_complex complex = WC::weak_witness_complex(table, 2);
  // Weakly witnessed subsets of up to 3 landmarks, by the definition: some
  // witness has all of them at least as close as any other landmark.
  const std::vector<std::size_t>& L = landmarks.landmarks;
  const unsigned m = unsigned(L.size());
  auto witnessed = [&](unsigned mask) {
    for(std::size_t w = 0; w < points.size(); ++w) {
      double far_in = 0, near_out = 1e300;
      for(unsigned i = 0; i < m; ++i) {
        const double d = metric.distance(w, L[i]);
        if(mask & (1u << i)) far_in = std::max(far_in, d);
        else near_out = std::min(near_out, d);
      }
      if(far_in <= near_out) return true;
    }
    return false;
  };
  EXPECT_EQ(mr_test::simplex_set(complex), complex_by_definition(L, witnessed));
  EXPECT_GT(complex.number_of_simplices(2), 0u);
}

TEST(WeakWitnessComplex, CircleFromFurthestPointLandmarks)
{
  const SC::Point_cloud_d circle = SC::sample_circle(3000, 1., 9);
  const WC::Euclidean_metric metric(circle);
  const WC::Landmark_sequence s = WC::furthest_point_sampling(metric, 50);
  WC::Nearest_landmark_table<WC::Euclidean_metric> table(metric, 3);
  for(std::size_t l : s.landmarks) table.insert(l);
  const std::vector<std::size_t> betti = SC::betti_numbers(WC::weak_witness_complex(table, 2));
  ASSERT_GE(betti.size(), 2u);
  EXPECT_EQ(betti[0], 1u);
  EXPECT_EQ(betti[1], 1u);
  for(std::size_t i = 2; i < betti.size(); ++i) EXPECT_EQ(betti[i], 0u);
  try {
    WC::weak_witness_complex(table, 3);
    FAIL();
  } catch(const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "a weak witness complex of dimension 3 needs lists of at least 4 landmarks, they have 3");
  }
}

TEST(RelaxedWitnessComplex, EqualsTheDefinitionByBruteForce)
{
  const SC::Point_cloud_d points = SC::sample_sphere(250, 2, 1., 12);
  const WC::Euclidean_metric metric(points);
  const WC::Landmark_sequence landmarks = WC::random_landmarks(metric, 12, 5);
  const std::vector<std::size_t>& L = landmarks.landmarks;
  const unsigned m = unsigned(L.size());
  WC::Nearest_landmark_table<WC::Euclidean_metric> full(metric, m), short_lists(metric, 3);
  for(std::size_t l : L) { full.insert(l); short_lists.insert(l); }
  // nu = 0 is the weak witness complex.
  EXPECT_EQ(mr_test::simplex_set(WC::relaxed_witness_complex(short_lists, 2, 0.)), mr_test::simplex_set(WC::weak_witness_complex(short_lists, 2)));
  const double nu = 0.15;
  // A witness witnesses a set of j landmarks all within d_j + nu, d_j its j-th nearest landmark distance.
  auto witnessed = [&](unsigned mask) {
    const std::size_t j = std::size_t(__builtin_popcount(mask));
    for(std::size_t w = 0; w < points.size(); ++w) {
      std::vector<double> d;
      double far_in = 0;
      for(unsigned i = 0; i < m; ++i) {
        d.push_back(metric.distance(w, L[i]));
        if(mask & (1u << i)) far_in = std::max(far_in, d.back());
      }
      std::sort(d.begin(), d.end());
      if(far_in <= d[j - 1] + nu) return true;
    }
    return false;
  };
  const auto got = mr_test::simplex_set(WC::relaxed_witness_complex(full, 2, nu));
  EXPECT_EQ(got, complex_by_definition(L, witnessed));
  EXPECT_GT(got.size(), mr_test::simplex_set(WC::weak_witness_complex(full, 2)).size());
}
