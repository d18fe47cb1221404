#include "sceam/tsp/open_path_solver.hpp"

#include <gtest/gtest.h>

#include "random_instances.hpp"
#include "sceam/tsp/held_karp.hpp"
#include "sceam/tsp/local_search.hpp"

namespace sceam {
namespace {

TEST(OpenPathSolverTest, ExactUpToTheLimitThenAntColony) {
  const GoalOrderOptions options;
  const OrderResult exact = SolveOpenPath(testing::RandomInstance(13, 1), options);
  EXPECT_EQ(exact.method, OrderMethod::kHeldKarp);
  EXPECT_TRUE(exact.proven_optimal);

  const Eigen::MatrixXd distances = testing::RandomInstance(14, 1);
  const OrderResult heuristic = SolveOpenPath(distances, options, 20);
  EXPECT_EQ(heuristic.method, OrderMethod::kAntColony);
  EXPECT_FALSE(heuristic.proven_optimal);
  EXPECT_LE(heuristic.iterations, 20);
  EXPECT_TRUE(IsOpenPathOrder(heuristic.path.order, 14));
  EXPECT_LE(heuristic.path.length, 1.02 * HeldKarpOpenPath(distances).length);
}

TEST(OpenPathSolverTest, OneGoalIsTriviallyOptimal) {
  const OrderResult result = SolveOpenPath(testing::RandomInstance(2, 0), GoalOrderOptions{});
  EXPECT_EQ(result.path.order, std::vector<int>{1});
  EXPECT_TRUE(result.proven_optimal);
  EXPECT_TRUE(SolveOpenPath(testing::RandomInstance(1, 0), GoalOrderOptions{}).path.order.empty());
}

TEST(OpenPathSolverTest, ZeroBudgetStillReturnsALocallyOptimalPath) {
  const Eigen::MatrixXd distances = testing::RandomInstance(30, 9);
  const OrderResult result = SolveOpenPath(distances, GoalOrderOptions{}, 0);
  ASSERT_TRUE(IsOpenPathOrder(result.path.order, 30));
  OpenPath improved = result.path;
  EXPECT_FALSE(TwoOpt(distances, improved));
}

TEST(LocalSearchTest, TwoOptNeverLengthensAndEndsAtALocalOptimum) {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const Eigen::MatrixXd distances = testing::RandomInstance(20, seed);
    OpenPath path = NearestNeighbourOpenPath(distances);
    const double before = path.length;
    TwoOpt(distances, path);
    EXPECT_TRUE(IsOpenPathOrder(path.order, 20));
    EXPECT_LE(path.length, before + 1e-12);
    EXPECT_NEAR(path.length, OpenPathLength(distances, path.order), 1e-9);
    EXPECT_FALSE(TwoOpt(distances, path));
  }
}

TEST(LocalSearchTest, NearestNeighbourTakesTheClosestGoalEachTime) {
  Eigen::MatrixXd distances(4, 4);
  distances << 0, 5, 1, 9,  //
      5, 0, 3, 2,           //
      1, 3, 0, 7,           //
      9, 2, 7, 0;
  const OpenPath path = NearestNeighbourOpenPath(distances);
  EXPECT_EQ(path.order, (std::vector<int>{2, 1, 3}));
  EXPECT_DOUBLE_EQ(path.length, 6.0);
}

}  // namespace
}  // namespace sceam
