// The choice of the plateau on hand-made steps: the longest and the finest run, the runs a
// closed manifold allows, the coarse steps left out, the warnings, and the
// cone fraction that tells coarse steps.
#include <CGAL/Witness_complex.h>

#include <CGAL/Simplicial_complex_d/Abstract_simplicial_complex.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;
using Betti = std::vector<std::size_t>;

TEST(Multiscale, LongestPlateauOnHandMadeSteps)
{
  std::vector<WC::Scale_step> steps{{1, INFINITY, 1, {1, 0}}, {2, 8., 3, {1, 0}}, {3, 4., 6, {1, 0}},
                                    {4, 2., 8, {1, 1}},       {5, 1., 9, {1, 1}}, {6, 0.1, 9, {1, 1}},
                                    {7, 0.09, 9, {3, 0}}};
  const WC::Betti_plateau p = WC::longest_plateau(steps);
  EXPECT_EQ(p.betti_numbers, (Betti{1, 1}));
  EXPECT_EQ(p.first_step, 3u);
  EXPECT_EQ(p.last_step, 5u);
  EXPECT_EQ(p.landmarks_from, 4u);
  EXPECT_EQ(p.landmarks_to, 6u);
  EXPECT_DOUBLE_EQ(p.length, std::log(20.));
}

// The finest plateau: a solid torus (1 1 0, length log 4) then a torus
// (1 2 1, length log 2, half as long): the torus is taken, the solid torus
// is the runner-up, and the warning says the finer was taken. A finer run
// under 40% of the longest (3 4 0, length log 1.5) or shorter than 0.2 is
// not; finest_fraction 1 takes the longest.
TEST(Multiscale, FinestPlateauOnHandMadeSteps)
{
  std::vector<WC::Scale_step> steps{{1, INFINITY, 1, {1, 0, 0}}, {2, 8., 3, {1, 1, 0}}, {3, 2., 6, {1, 1, 0}},
                                    {4, 1., 8, {1, 2, 1}},       {5, 0.5, 9, {1, 2, 1}}, {6, 0.45, 9, {3, 4, 0}},
                                    {7, 0.3, 9, {3, 4, 0}}};
  const WC::Betti_plateau p = WC::finest_plateau(steps);
  EXPECT_EQ(p.betti_numbers, (Betti{1, 2, 1}));
  EXPECT_EQ(p.landmarks_from, 4u);
  EXPECT_EQ(p.landmarks_to, 5u);
  EXPECT_DOUBLE_EQ(p.length, std::log(2.));
  const WC::Betti_plateau second = WC::runner_up_plateau(steps, p);
  EXPECT_EQ(second.betti_numbers, (Betti{1, 1, 0}));
  EXPECT_EQ(WC::plateau_warnings(steps, p, second, 3, 1000).front(),
            "two plateaus with different Betti numbers, the finer taken, 50% as long as the coarser: 1 2 1 (landmarks 4 "
            "to 5, length 0.69) and 1 1 0 (landmarks 2 to 3, length 1.39)");
  WC::Plateau_rule longest;
  longest.finest_fraction = 1;
  EXPECT_EQ(WC::finest_plateau(steps, longest).betti_numbers, (Betti{1, 1, 0}));
  EXPECT_EQ(WC::longest_plateau(steps).betti_numbers, (Betti{1, 1, 0}));
  WC::Plateau_rule long_enough;
  long_enough.min_finest_length = 0.8;  // the torus's log 2 = 0.69 is too short to be taken for being finer
  EXPECT_EQ(WC::finest_plateau(steps, long_enough).betti_numbers, (Betti{1, 1, 0}));
  EXPECT_EQ(WC::plateau_rule(WC::parameters::finest_plateau_fraction(0.7)).finest_fraction, 0.7);
}

// With closed_manifold, only runs whose Betti numbers satisfy Z/2 Poincare
// duality count: the contractible start and the 1 3 0 are skipped, even longer.
TEST(Multiscale, ClosedManifoldPlateauSkipsRunsWithoutDuality)
{
  EXPECT_TRUE(WC::closed_manifold_betti_numbers({1, 2, 1}));
  EXPECT_TRUE(WC::closed_manifold_betti_numbers({1, 1, 1, 1}));
  EXPECT_TRUE(WC::closed_manifold_betti_numbers({2, 0, 2}));
  EXPECT_TRUE(WC::closed_manifold_betti_numbers({1}));
  EXPECT_FALSE(WC::closed_manifold_betti_numbers({1, 0, 0}));
  EXPECT_FALSE(WC::closed_manifold_betti_numbers({1, 1, 0, 1}));
  EXPECT_FALSE(WC::closed_manifold_betti_numbers({0, 0, 0}));
  EXPECT_FALSE(WC::closed_manifold_betti_numbers({}));
  std::vector<WC::Scale_step> steps{{1, INFINITY, 1, {1, 0, 0}}, {2, 64., 3, {1, 0, 0}},  {3, 8., 6, {1, 0, 0}},
                                    {4, 4., 8, {1, 0, 1}},       {5, 2., 9, {1, 0, 1}},   {6, 1.9, 9, {1, 2, 1}},
                                    {7, 1.5, 9, {1, 2, 1}},      {8, 1.2, 9, {1, 3, 0}},  {9, 0.2, 9, {1, 3, 0}}};
  const WC::Betti_plateau any = WC::longest_plateau(steps);
  EXPECT_EQ(any.betti_numbers, (Betti{1, 0, 0}));
  EXPECT_FALSE(any.closed_manifold_betti);
  WC::Plateau_rule closed_rule;
  closed_rule.closed_manifold = true;
  const WC::Betti_plateau closed = WC::longest_plateau(steps, closed_rule);
  EXPECT_EQ(closed.betti_numbers, (Betti{1, 0, 1}));
  EXPECT_TRUE(closed.closed_manifold_betti);
  EXPECT_EQ(closed.first_step, 3u);
  EXPECT_EQ(closed.last_step, 4u);
  EXPECT_DOUBLE_EQ(closed.length, std::log(2.));
  // No run with duality: the longest of all.
  steps.resize(3);
  const WC::Betti_plateau fallback = WC::longest_plateau(steps, closed_rule);
  EXPECT_EQ(fallback.betti_numbers, (Betti{1, 0, 0}));
  EXPECT_FALSE(fallback.closed_manifold_betti);
  EXPECT_DOUBLE_EQ(fallback.length, std::log(8.));
}

// Coarse steps (complexes nearly a cone) break runs and are on no plateau,
// unless all are; the runner-up is the longest run with other Betti numbers.
TEST(Multiscale, CoarseStepsAreOnNoPlateau)
{
  std::vector<WC::Scale_step> steps{{1, INFINITY, 1, {1, 0, 0}, 1.}, {2, 64., 3, {1, 0, 0}, 1.}, {3, 8., 6, {1, 0, 0}, 0.9},
                                    {4, 4., 8, {1, 0, 0}, 0.6},      {5, 2., 9, {1, 2, 1}, 0.2},  {6, 1., 9, {1, 2, 1}, 0.1},
                                    {7, 0.9, 9, {1, 0, 0}, 0.5},     {8, 0.8, 9, {1, 0, 0}, 0.05}, {9, 0.6, 9, {1, 0, 0}, 0.04}};
  const WC::Betti_plateau p = WC::longest_plateau(steps);
  EXPECT_TRUE(p.found);
  EXPECT_EQ(p.betti_numbers, (Betti{1, 2, 1}));
  EXPECT_EQ(p.first_step, 4u);
  EXPECT_EQ(p.last_step, 5u);
  EXPECT_DOUBLE_EQ(p.length, std::log(2.));
  // Step 6 (cone fraction 0.5) is coarse: the run after it is 7 to 8.
  const WC::Betti_plateau second = WC::runner_up_plateau(steps, p);
  EXPECT_EQ(second.betti_numbers, (Betti{1, 0, 0}));
  EXPECT_EQ(second.first_step, 7u);
  EXPECT_EQ(second.last_step, 8u);
  EXPECT_DOUBLE_EQ(second.length, std::log(0.8 / 0.6));
  // Without the rule the contractible start wins, and the 1 2 1 is second.
  WC::Plateau_rule every_step;
  every_step.coarse_cone_fraction = 2;
  const WC::Betti_plateau coarse = WC::longest_plateau(steps, every_step);
  EXPECT_EQ(coarse.betti_numbers, (Betti{1, 0, 0}));
  EXPECT_EQ(coarse.first_step, 1u);
  EXPECT_EQ(WC::runner_up_plateau(steps, coarse, every_step).betti_numbers, (Betti{1, 2, 1}));
  EXPECT_FALSE(WC::coarse_steps_needed(steps));
  // When the fine steps hold no run of positive length, the coarse ones count.
  std::vector<WC::Scale_step> no_fine_run(steps.begin(), steps.begin() + 5);
  no_fine_run.push_back({6, 1., 9, {1, 3, 1}, 0.1});
  EXPECT_TRUE(WC::coarse_steps_needed(no_fine_run));
  EXPECT_EQ(WC::longest_plateau(no_fine_run).first_step, 1u);
  EXPECT_EQ(WC::longest_plateau(no_fine_run).last_step, 3u);
  // All coarse: the longest of all.
  steps.resize(4);
  const WC::Betti_plateau all_coarse = WC::longest_plateau(steps);
  EXPECT_EQ(all_coarse.first_step, 1u);
  EXPECT_EQ(all_coarse.last_step, 3u);
  EXPECT_FALSE(WC::runner_up_plateau(steps, all_coarse).found);
}

// The warnings, sentence by sentence.
TEST(Multiscale, PlateauWarnings)
{
  std::vector<WC::Scale_step> steps{{1, INFINITY, 1, {1, 0, 0}, 1.}, {2, 8., 3, {1, 0, 0}, 1.}, {3, 4., 6, {1, 0, 0}, 0.8}};
  WC::Betti_plateau p = WC::longest_plateau(steps);
  WC::Betti_plateau second = WC::runner_up_plateau(steps, p);
  EXPECT_EQ(WC::plateau_warnings(steps, p, second, 3, 1000),
            (std::vector<std::string>{"the plateau's complexes are nearly cones over one landmark (cone fraction at least 0.50), and the "
                                      "finer steps hold no plateau: the landmarks are too few to sample the manifold (allow more, or give a denser sample)",
                                      "the plateau holds 3 landmarks only", "the plateau runs to the last recorded step (3 landmarks): "
                                                                            "more landmarks could lengthen it or end it"}));
  steps = {{1, INFINITY, 1, {1, 0, 0}, 1.}, {20, 8., 3, {1, 1, 0}, 0.1}, {30, 4., 6, {1, 1, 0}, 0.1},
           {40, 3., 6, {1, 2, 1}, 0.1},     {50, 1.6, 6, {1, 2, 1}, 0.1}, {60, 1.5, 6, {1, 5, 1}, 0.1}};
  p = WC::longest_plateau(steps);
  second = WC::runner_up_plateau(steps, p);
  EXPECT_EQ(p.betti_numbers, (Betti{1, 1, 0}));
  EXPECT_EQ(WC::plateau_warnings(steps, p, second, 3, 1000),
            (std::vector<std::string>{"two plateaus with different Betti numbers, the second 91% as long as the first: 1 1 0 (landmarks "
                                      "20 to 30, length 0.69) and 1 2 1 (landmarks 40 to 50, length 0.63)"}));
  steps = {{10, 8., 3, {1, 1}, 0.1}, {20, 7., 3, {1, 1}, 0.1}, {30, 1., 6, {2, 0}, 0.1}};
  p = WC::longest_plateau(steps);
  EXPECT_EQ(WC::plateau_warnings(steps, p, WC::runner_up_plateau(steps, p), 2, 30),
            (std::vector<std::string>{"the plateau is short: its scale changes by a factor 1.14 only (length 0.13)"}));
}

// The cone fraction: 1 for a cone, about 1 / (vertices) for a fine complex.
TEST(Multiscale, ConeFraction)
{
  SC::Abstract_simplicial_complex cone, cycle;
  for(SC::Vertex_id v = 1; v <= 6; ++v) {
    cone.insert({0, v, SC::Vertex_id(v % 6 + 1)});
    cycle.insert({SC::Vertex_id(v - 1), v});
  }
  cycle.insert({0, 6});
  EXPECT_DOUBLE_EQ(WC::internal::cone_fraction(3, cone), 1.);
  // The hexagon 1..6: the apex cones its 6 vertices and 6 edges, all of them.
  EXPECT_DOUBLE_EQ(WC::internal::cone_fraction(2, cone), 1.);
  // A 7-cycle: the apex 0 (smallest of the degree-2 vertices) cones its 2 neighbors, of 6 vertices and 5 edges.
  EXPECT_DOUBLE_EQ(WC::internal::cone_fraction(2, cycle), 2. / 11.);
  SC::Abstract_simplicial_complex point;
  point.insert({4});
  EXPECT_DOUBLE_EQ(WC::internal::cone_fraction(2, point), 1.);
}

// The library's defaults (weak complex, relaxation 0.1 of the scale, coarse
// steps left out, 1000 landmarks) on seeded samples of manifolds of known
// topology, closed and with boundary, orientable or not, k = 1 to 3, in
// ambient dimensions 2 to 50, one with noise. None of these samples was used
// to choose the rule. Leaving every step in (the rule off), the plateau is
// the contractible start on the torus and the noisy torus.
