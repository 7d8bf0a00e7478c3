// NSGA-II and the random streams under the studies: the operators on benchmark problems with known
// Pareto fronts (ZDT1 convex, ZDT2 non-convex, Deb's constrained CONSTR), the sort and the crowding
// distance on hand-made sets, the 2-D hypervolume against the union of rectangles, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "gerotor/nsga2.hpp"
#include "gerotor/random.hpp"

namespace gerotor {
namespace {

Individual with_objectives(std::vector<double> f, double violation = 0) {
  Individual ind;
  ind.objectives = std::move(f);
  ind.violation = Violation::of(violation);
  return ind;
}

/// Inverted generational distance: mean distance from points of the true front to the nearest found point.
double inverted_generational_distance(const std::vector<Individual>& found, const std::vector<std::pair<double, double>>& truth) {
  double sum = 0;
  for (const auto& [t1, t2] : truth) {
    double best = 1e300;
    for (const auto& ind : found) best = std::min(best, std::hypot(ind.objectives[0] - t1, ind.objectives[1] - t2));
    sum += best;
  }
  return sum / static_cast<double>(truth.size());
}

/// ZDT1 (convex front f2 = 1 − √f1) or ZDT2 (non-convex f2 = 1 − f1²), 30 variables in [0, 1].
MultiObjectiveProblem zdt(int which) {
  MultiObjectiveProblem p;
  p.lower.assign(30, 0.0);
  p.upper.assign(30, 1.0);
  p.evaluate = [which](const std::vector<std::vector<double>>& xs, std::vector<std::vector<double>>& f, std::vector<Violation>& v,
                       std::vector<std::vector<double>>&) {
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const auto& x = xs[i];
      double sum = 0;
      for (std::size_t k = 1; k < x.size(); ++k) sum += x[k];
      const double g = 1 + 9 * sum / static_cast<double>(x.size() - 1);
      const double ratio = x[0] / g;
      f[i] = {x[0], g * (1 - (which == 1 ? std::sqrt(ratio) : ratio * ratio))};
      v[i] = Violation{};
    }
  };
  return p;
}

std::vector<std::pair<double, double>> zdt_front(int which) {
  std::vector<std::pair<double, double>> t;
  for (int i = 0; i <= 500; ++i) {
    const double f1 = i / 500.0;
    t.emplace_back(f1, which == 1 ? 1 - std::sqrt(f1) : 1 - f1 * f1);
  }
  return t;
}

TEST(Random, SameSeedAndStreamSameNumbersOtherStreamsDiffer) {
  Random a(42, 7), b(42, 7), c(42, 8), d(43, 7);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.bits();
    EXPECT_EQ(x, b.bits());
    EXPECT_NE(x, c.bits());
    EXPECT_NE(x, d.bits());
  }
}

TEST(Random, UniformAndNormalMomentsAndUnbiasedIntegers) {
  Random r(1);
  const int n = 200000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0, sn4 = 0;
  std::vector<int> counts(6, 0);
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    su2 += u * u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
    sn4 += z * z * z * z;
    ++counts[r.below(6)];
  }
  // Standard errors: uniform mean 0.00065, normal mean 0.0022, variance 0.0032, kurtosis 0.022.
  EXPECT_NEAR(su / n, 0.5, 0.004);
  EXPECT_NEAR(su2 / n - (su / n) * (su / n), 1.0 / 12, 0.002);
  EXPECT_NEAR(sn / n, 0.0, 0.012);
  EXPECT_NEAR(sn2 / n, 1.0, 0.016);
  EXPECT_NEAR(sn4 / n, 3.0, 0.12);
  for (int c : counts) EXPECT_NEAR(c / static_cast<double>(n), 1.0 / 6, 0.005);
}

TEST(Nsga2, FastNonDominatedSortOnAHandMadeSet) {
  std::vector<Individual> set = {with_objectives({1, 5}), with_objectives({2, 3}), with_objectives({4, 1}),  // front 0
                                 with_objectives({2, 5}), with_objectives({3, 4}),                          // front 1
                                 with_objectives({5, 5}),                                                   // front 2
                                 with_objectives({0, 0}, 0.5)};  // infeasible: behind every feasible one
  const auto fronts = sort_into_fronts(set);
  ASSERT_EQ(fronts.size(), 4u);
  EXPECT_EQ(std::set<std::size_t>(fronts[0].begin(), fronts[0].end()), (std::set<std::size_t>{0, 1, 2}));
  EXPECT_EQ(std::set<std::size_t>(fronts[1].begin(), fronts[1].end()), (std::set<std::size_t>{3, 4}));
  EXPECT_EQ(fronts[2], std::vector<std::size_t>{5});
  EXPECT_EQ(fronts[3], std::vector<std::size_t>{6});
  EXPECT_EQ(set[4].rank, 1u);
}

TEST(Nsga2, ConstrainedDominationFollowsDebsRules) {
  const Individual feasible_bad = with_objectives({9, 9}), feasible_good = with_objectives({1, 1});
  const Individual slightly_infeasible = with_objectives({0, 0}, 0.1), very_infeasible = with_objectives({0, 0}, 2);
  EXPECT_TRUE(constrained_dominates(feasible_bad, slightly_infeasible));
  EXPECT_TRUE(constrained_dominates(slightly_infeasible, very_infeasible));
  EXPECT_TRUE(constrained_dominates(feasible_good, feasible_bad));
  EXPECT_FALSE(constrained_dominates(feasible_bad, feasible_good));
  EXPECT_FALSE(constrained_dominates(with_objectives({1, 2}), with_objectives({2, 1})));
  EXPECT_FALSE(constrained_dominates(feasible_good, feasible_good));
}

TEST(Nsga2, CrowdingDistanceByHand) {
  // Four points on a line from (0, 3) to (3, 0): ends infinite, inner ones (2/3 + 2/3) = 4/3 and the same.
  std::vector<Individual> set = {with_objectives({0, 3}), with_objectives({1, 2}), with_objectives({2.5, 0.5}), with_objectives({3, 0})};
  assign_crowding(set, {0, 1, 2, 3});
  EXPECT_TRUE(std::isinf(set[0].crowding));
  EXPECT_TRUE(std::isinf(set[3].crowding));
  EXPECT_NEAR(set[1].crowding, 2 * (2.5 - 0) / 3, 1e-15);
  EXPECT_NEAR(set[2].crowding, 2 * (3 - 1) / 3.0, 1e-15);
}

TEST(Nsga2, HypervolumeIsTheAreaOfTheUnionOfRectangles) {
  const std::vector<Individual> front = {with_objectives({1, 3}), with_objectives({2, 2}), with_objectives({3, 1}),
                                         with_objectives({2.5, 2.5})};  // the last is dominated: adds nothing
  // Union of [1,4]x[3,4], [2,4]x[2,4], [3,4]x[1,4] = 3 + 2 + 1 = 6.
  EXPECT_DOUBLE_EQ(hypervolume_2d(front, 4, 4), 6.0);
  // Monte Carlo estimate of the same area, independently.
  Random r(3);
  int inside = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = r.uniform(0, 4), y = r.uniform(0, 4);
    inside += std::any_of(front.begin(), front.end(), [&](const Individual& p) { return p.objectives[0] <= x && p.objectives[1] <= y; });
  }
  EXPECT_NEAR(16.0 * inside / n, 6.0, 0.06);
}

TEST(Nsga2, ConvergesToTheConvexZdt1Front) {
  Nsga2Settings s;
  s.population = 100;
  s.generations = 250;
  const Nsga2Result r = run_nsga2(zdt(1), s);
  const auto front = pareto_front(r.population);
  EXPECT_EQ(r.evaluations, 100u * 251u);
  EXPECT_GE(front.size(), 60u) << "the front should be well populated";
  const double igd = inverted_generational_distance(front, zdt_front(1));
  EXPECT_LT(igd, 0.01) << "random search reaches about 1; a working NSGA-II about 0.005";
  // Hypervolume to (1, 1) of the true front: ∫(1 − (1 − √f1)) = 2/3.
  EXPECT_GT(hypervolume_2d(front, 1, 1), 0.66 * 0.98);
}

TEST(Nsga2, ConvergesToTheNonConvexZdt2Front) {
  Nsga2Settings s;
  s.population = 100;
  s.generations = 250;
  s.seed = 5;
  const auto front = pareto_front(run_nsga2(zdt(2), s).population);
  EXPECT_LT(inverted_generational_distance(front, zdt_front(2)), 0.01);
  EXPECT_GT(hypervolume_2d(front, 1, 1), (1.0 / 3) * 0.97);  // true: ∫ f1² = 1/3
}

TEST(Nsga2, RespectsConstraintsOnDebsConstrProblem) {
  // CONSTR: min (x1, (1 + x2)/x1), x1 ∈ [0.1, 1], x2 ∈ [0, 5], s.t. x2 + 9x1 ≥ 6 and −x2 + 9x1 ≥ 1.
  // Front: x2 = 6 − 9x1 for x1 ∈ [7/18, 2/3], x2 = 0 for x1 ∈ [2/3, 1].
  MultiObjectiveProblem p;
  p.lower = {0.1, 0.0};
  p.upper = {1.0, 5.0};
  p.evaluate = [](const std::vector<std::vector<double>>& xs, std::vector<std::vector<double>>& f, std::vector<Violation>& v,
                       std::vector<std::vector<double>>&) {
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const double x1 = xs[i][0], x2 = xs[i][1];
      f[i] = {x1, (1 + x2) / x1};
      v[i] = Violation::of(std::max(0.0, 6 - (x2 + 9 * x1)) + std::max(0.0, 1 - (-x2 + 9 * x1)));
    }
  };
  Nsga2Settings s;
  s.population = 100;
  s.generations = 200;
  const auto front = pareto_front(run_nsga2(p, s).population);
  ASSERT_GE(front.size(), 50u);
  double worst = 0, mean = 0;
  for (const auto& ind : front) {
    const double f1 = ind.objectives[0];
    const double x2 = f1 < 2.0 / 3 ? 6 - 9 * f1 : 0.0;
    const double f2_true = (1 + x2) / f1;
    EXPECT_GE(f1, 7.0 / 18 - 1e-9);
    worst = std::max(worst, ind.objectives[1] / f2_true - 1);
    mean += (ind.objectives[1] / f2_true - 1) / static_cast<double>(front.size());
  }
  EXPECT_LT(mean, 0.01) << "front members within 1 % of the true front on average";
  EXPECT_LT(worst, 0.05) << "and every one within 5 %";
}

TEST(Nsga2, SameSeedSameResultAndBatchesOfThePopulation) {
  auto problem = zdt(1);
  std::size_t calls = 0, largest_batch = 0;
  auto counting = problem;
  counting.evaluate = [&](const std::vector<std::vector<double>>& xs, std::vector<std::vector<double>>& f, std::vector<Violation>& v,
                          std::vector<std::vector<double>>& d) {
    ++calls;
    largest_batch = std::max(largest_batch, xs.size());
    problem.evaluate(xs, f, v, d);
  };
  Nsga2Settings s;
  s.population = 20;
  s.generations = 15;
  const auto a = run_nsga2(counting, s), b = run_nsga2(problem, s);
  ASSERT_EQ(a.population.size(), b.population.size());
  for (std::size_t i = 0; i < a.population.size(); ++i) EXPECT_EQ(a.population[i].x, b.population[i].x);
  EXPECT_EQ(calls, 16u);
  EXPECT_EQ(largest_batch, 20u);
  s.seed = 2;
  EXPECT_NE(run_nsga2(problem, s).population[0].x, a.population[0].x);
}

TEST(Nsga2, CancelStopsAfterTheCurrentGenerationAndNonFiniteObjectivesAreSafe) {
  std::atomic<bool> cancel{false};
  MultiObjectiveProblem p;
  p.lower = {0, 0};
  p.upper = {1, 1};
  p.evaluate = [](const std::vector<std::vector<double>>& xs, std::vector<std::vector<double>>& f, std::vector<Violation>& v,
                       std::vector<std::vector<double>>&) {
    for (std::size_t i = 0; i < xs.size(); ++i) {
      f[i] = {xs[i][0] < 0.1 ? std::nan("") : xs[i][0], 1 - xs[i][1]};
      v[i] = xs[i][1] > 0.9 ? Violation{1, std::nan("")} : Violation{};  // a NaN amount: NSGA-II makes it infinite
    }
  };
  Nsga2Settings s;
  s.cancel = &cancel;
  s.generations = 1000;
  s.progress = [&](std::size_t done, std::size_t) {
    if (done == 3) cancel = true;
  };
  const auto r = run_nsga2(p, s);
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.generations_run, 3u);
  for (const auto& ind : pareto_front(r.population)) {
    EXPECT_TRUE(std::isfinite(ind.objectives[0]));
    EXPECT_LE(ind.x[1], 0.9);
  }
}

TEST(Nsga2, TwoObjectiveFrontMatchesBruteForceAndKeepsData) {
  Random r(11);
  std::vector<Individual> set;
  for (int i = 0; i < 400; ++i) {
    Individual ind = with_objectives({std::round(r.uniform(0, 20)), std::round(r.uniform(0, 20))}, r.uniform() < 0.1 ? 1.0 : 0.0);
    ind.data = {static_cast<double>(i)};
    set.push_back(ind);
  }
  const auto front = pareto_front(set);
  std::set<std::vector<double>> expected;
  for (const auto& a : set) {
    if (!a.violation.feasible()) continue;
    bool dominated = false;
    for (const auto& b : set) dominated = dominated || (b.violation.feasible() && dominates(b.objectives, a.objectives));
    if (!dominated) expected.insert(a.objectives);
  }
  std::set<std::vector<double>> found;
  for (const auto& f : front) {
    found.insert(f.objectives);
    ASSERT_EQ(f.data.size(), 1u);
    EXPECT_EQ(set[static_cast<std::size_t>(f.data[0])].objectives, f.objectives) << "data travels with its individual";
  }
  EXPECT_EQ(found, expected);
  EXPECT_EQ(front.size(), expected.size()) << "no duplicates";
}

TEST(Nsga2, ACancelDuringTheLastGenerationIsReportedAndTheLastWholePopulationKept) {
  std::atomic<bool> cancel{false};
  std::size_t calls = 0;
  MultiObjectiveProblem p = zdt(1);
  auto inner = p.evaluate;
  p.evaluate = [&](const std::vector<std::vector<double>>& xs, std::vector<std::vector<double>>& f, std::vector<Violation>& v,
                   std::vector<std::vector<double>>& d) {
    inner(xs, f, v, d);
    if (++calls == 3) cancel = true;  // during the evaluation of generation 2's offspring, the last one
  };
  Nsga2Settings s;
  s.population = 10;
  s.generations = 2;
  s.cancel = &cancel;
  const auto r = run_nsga2(p, s);
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.generations_run, 1u);
  EXPECT_EQ(r.population.size(), 10u);
}

}  // namespace
}  // namespace gerotor
