#include "sceam/tsp/ant_colony.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "random_instances.hpp"
#include "sceam/tsp/held_karp.hpp"
#include "sceam/tsp/local_search.hpp"

namespace sceam {
namespace {

class AntColonyTest : public ::testing::TestWithParam<AntColonyVariant> {
 protected:
  AntColonyOptions Options(std::uint64_t seed) const {
    AntColonyOptions options;
    options.variant = GetParam();
    options.seed = seed;
    return options;
  }
};

TEST_P(AntColonyTest, WithinOnePercentOfHeldKarpAtTwelveGoalsOnAverage) {
  // A quality bound over seeds, not per seed: another compiler (clang's sanitizer build)
  // rounds the pheromone powers differently and sends one seed's ants elsewhere.
  double gap_sum = 0.0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const Eigen::MatrixXd distances = testing::RandomInstance(13, 1000 + seed);
    const AntColonyResult result = AntColony(Options(seed)).Solve(distances);
    ASSERT_TRUE(IsOpenPathOrder(result.best.order, 13));
    EXPECT_NEAR(result.best.length, OpenPathLength(distances, result.best.order), 1e-9);
    const double gap = result.best.length / HeldKarpOpenPath(distances).length - 1.0;
    std::printf("seed %d: %.2f %% above the optimum\n", static_cast<int>(seed), 100.0 * gap);
    EXPECT_LE(gap, 0.05) << "seed " << seed;
    gap_sum += gap;
  }
  EXPECT_LE(gap_sum / 8.0, 0.01);
}

TEST_P(AntColonyTest, NeverWorseThanNearestNeighbourAtFortyGoals) {
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const Eigen::MatrixXd distances = testing::RandomInstance(41, 2000 + seed);
    const AntColonyResult result = AntColony(Options(seed)).Solve(distances);
    ASSERT_TRUE(IsOpenPathOrder(result.best.order, 41));
    EXPECT_LE(result.best.length, NearestNeighbourOpenPath(distances).length + 1e-9)
        << "seed " << seed;
  }
}

TEST_P(AntColonyTest, SameSeedSamePath) {
  const Eigen::MatrixXd distances = testing::RandomInstance(25, 3);
  const AntColonyResult first = AntColony(Options(11)).Solve(distances);
  const AntColonyResult second = AntColony(Options(11)).Solve(distances);
  EXPECT_EQ(first.best.order, second.best.order);
  EXPECT_EQ(first.best.length, second.best.length);
  EXPECT_EQ(first.iterations, second.iterations);
}

TEST_P(AntColonyTest, StaysWithinItsBudget) {
  const Eigen::MatrixXd distances = testing::RandomInstance(30, 4);
  AntColonyOptions options = Options(0);
  options.stagnation_iterations = 0;
  const AntColonyResult result = AntColony(options).Solve(distances, 7);
  EXPECT_EQ(result.iterations, 7);
  EXPECT_TRUE(result.budget_exhausted);
  EXPECT_TRUE(IsOpenPathOrder(result.best.order, 30));
}

INSTANTIATE_TEST_SUITE_P(Variants, AntColonyTest,
                         ::testing::Values(AntColonyVariant::kElitist,
                                           AntColonyVariant::kColonySystem,
                                           AntColonyVariant::kMaxMin));

TEST(AntColonyMethodTest, PlainAntSystemStopsOnStagnation) {
  // The method's rule: Ant System, every ant deposits, no elitist path.
  AntColonyOptions options;
  options.variant = AntColonyVariant::kElitist;
  options.elitist_weight = 0.0;
  options.two_opt_each_iteration = false;
  options.stagnation_iterations = 10;
  const Eigen::MatrixXd distances = testing::RandomInstance(11, 5);
  const AntColonyResult result = AntColony(options).Solve(distances, 1000);
  EXPECT_LT(result.iterations, 1000);
  EXPECT_FALSE(result.budget_exhausted);
  EXPECT_LE(result.best.length, 1.05 * HeldKarpOpenPath(distances).length);
}

TEST(AntColonyMethodTest, TrivialInstances) {
  for (int nodes = 1; nodes <= 2; ++nodes) {
    const AntColonyResult result =
        AntColony(AntColonyOptions{}).Solve(testing::RandomInstance(nodes, 0));
    EXPECT_TRUE(IsOpenPathOrder(result.best.order, nodes));
  }
}

}  // namespace
}  // namespace sceam
