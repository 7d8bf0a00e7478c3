// NSGA-II (Deb, Pratap, Agarwal, Meyarivan, IEEE TEC 6(2), 2002): elitist multi-objective evolution
// with fast non-dominated sorting, crowding distance, binary tournaments, simulated binary crossover
// (SBX) and polynomial mutation, both bounded (Deb & Agrawal 1995; Deb & Goyal 1996), and Deb's
// constrained domination (feasible beats infeasible; of two infeasible, the smaller violation wins,
// compared level first, then amount).
// Generic: the gerotor problem is in optimize.hpp. Deterministic for a seed; the population is
// evaluated in batches, so the caller may evaluate in parallel without changing the result.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

namespace gerotor {

/// How far an individual is from feasible, as a value: feasible (level 0), or infeasible at a level
/// (an individual of a higher level is always behind one of a lower level: e.g. 1 = a bound exceeded,
/// 2 = the design cannot be evaluated) by an amount within that level.
struct Violation {
  unsigned level = 0;  ///< 0: feasible
  double amount = 0;   ///< how far within the level (0 when feasible)

  [[nodiscard]] bool feasible() const { return level == 0; }
  /// Feasible when `amount` is 0, else infeasible at level 1 by `amount` (a negative or NaN amount: by infinity).
  static Violation of(double amount);
  /// Infeasible at `level` (≥ 1) by `amount`.
  static Violation at(unsigned level, double amount) { return Violation{level, amount}; }
  /// Smaller: feasible first, then the lower level, then the smaller amount.
  friend bool operator<(const Violation& a, const Violation& b) {
    return a.level != b.level ? a.level < b.level : a.amount < b.amount;
  }
  friend bool operator==(const Violation&, const Violation&) = default;
};

struct MultiObjectiveProblem {
  std::vector<double> lower, upper;  ///< bounds of the decision variables
  std::size_t objective_count = 2;   ///< all minimised
  /// Evaluates a batch: objectives[i] (objective_count values) and violation[i] (feasible, or how far
  /// from it) for x[i], and optionally data[i] (anything the caller wants carried with the individual,
  /// e.g. its other metrics). Called once per generation.
  std::function<void(const std::vector<std::vector<double>>& x, std::vector<std::vector<double>>& objectives,
                     std::vector<Violation>& violation, std::vector<std::vector<double>>& data)>
      evaluate;
};

struct Nsga2Settings {
  std::size_t population = 100;       ///< rounded up to an even number ≥ 4
  std::size_t generations = 100;
  double crossover_probability = 0.9;
  double crossover_eta = 15;          ///< SBX distribution index
  double mutation_probability = -1;   ///< per variable; < 0: 1/(number of variables)
  double mutation_eta = 20;           ///< polynomial mutation distribution index
  std::uint64_t seed = 1;
  const std::atomic<bool>* cancel = nullptr;
  /// Called after each generation with (generation done, generations).
  std::function<void(std::size_t, std::size_t)> progress;
};

struct Individual {
  std::vector<double> x;
  std::vector<double> objectives;
  Violation violation;
  std::size_t rank = 0;     ///< 0: the first non-dominated front
  double crowding = 0;      ///< crowding distance within its front (inf at the ends)
  std::vector<double> data; ///< what the evaluator attached
};

struct Nsga2Result {
  std::vector<Individual> population;  ///< the final population, ranked
  std::size_t generations_run = 0;
  std::size_t evaluations = 0;
  bool cancelled = false;
};

Nsga2Result run_nsga2(const MultiObjectiveProblem& problem, const Nsga2Settings& settings);

/// a dominates b: a no worse in every objective and better in one.
bool dominates(const std::vector<double>& a, const std::vector<double>& b);
/// Deb's constrained domination.
bool constrained_dominates(const Individual& a, const Individual& b);
/// Fast non-dominated sort: the fronts as indices into `individuals`; sets each one's rank.
std::vector<std::vector<std::size_t>> sort_into_fronts(std::vector<Individual>& individuals);
/// Crowding distances of one front (objectives normalised by the front's range).
void assign_crowding(std::vector<Individual>& individuals, const std::vector<std::size_t>& front);
/// The feasible non-dominated members, without duplicates (same objectives), sorted by the first
/// objective (O(n log n) for two objectives, O(n²) otherwise).
std::vector<Individual> pareto_front(const std::vector<Individual>& individuals);
/// Area dominated by a two-objective front up to the reference point (larger is better).
double hypervolume_2d(const std::vector<Individual>& front, double reference_f1, double reference_f2);

}  // namespace gerotor
