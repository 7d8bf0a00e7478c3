// NSGA-II, following Deb et al. (2002) and the operators of Deb's reference implementation.
#include "gerotor/nsga2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "gerotor/random.hpp"

namespace gerotor {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

/// Crowded comparison (≺n): lower rank, then larger crowding distance.
bool crowded_better(const Individual& a, const Individual& b) {
  if (a.rank != b.rank) return a.rank < b.rank;
  return a.crowding > b.crowding;
}

/// Binary tournament by constrained domination, then crowding; ties by a coin. The two contestants are
/// drawn with replacement (Deb's code walks two shuffled permutations instead; the selection pressure
/// is the same in expectation).
const Individual& tournament(const std::vector<Individual>& population, Random& random) {
  const Individual& a = population[random.below(population.size())];
  const Individual& b = population[random.below(population.size())];
  if (constrained_dominates(a, b)) return a;
  if (constrained_dominates(b, a)) return b;
  if (a.crowding > b.crowding) return a;
  if (b.crowding > a.crowding) return b;
  return random.uniform() < 0.5 ? a : b;
}

/// SBX with bounds: spread factor drawn so that children stay inside [low, high].
void simulated_binary_crossover(std::vector<double>& c1, std::vector<double>& c2, const MultiObjectiveProblem& problem,
                                const Nsga2Settings& s, Random& random) {
  if (random.uniform() > s.crossover_probability) return;
  const double eta = s.crossover_eta;
  for (std::size_t i = 0; i < c1.size(); ++i) {
    if (random.uniform() > 0.5) continue;
    const double low = problem.lower[i], high = problem.upper[i];
    if (std::abs(c1[i] - c2[i]) <= 1e-14 * std::max(1.0, std::abs(high - low))) continue;
    const double y1 = std::min(c1[i], c2[i]), y2 = std::max(c1[i], c2[i]);
    const double u = random.uniform();
    auto spread = [&](double beta) {
      const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
      return u <= 1.0 / alpha ? std::pow(u * alpha, 1.0 / (eta + 1.0)) : std::pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
    };
    const double beta_low = 1.0 + 2.0 * (y1 - low) / (y2 - y1);
    const double beta_high = 1.0 + 2.0 * (high - y2) / (y2 - y1);
    double child1 = 0.5 * ((y1 + y2) - spread(beta_low) * (y2 - y1));
    double child2 = 0.5 * ((y1 + y2) + spread(beta_high) * (y2 - y1));
    child1 = std::clamp(child1, low, high);
    child2 = std::clamp(child2, low, high);
    if (random.uniform() < 0.5) std::swap(child1, child2);
    c1[i] = child1;
    c2[i] = child2;
  }
}

/// Polynomial mutation with bounds (the perturbation's distribution is scaled to the distance to each bound).
void polynomial_mutation(std::vector<double>& x, const MultiObjectiveProblem& problem, double probability, double eta,
                         Random& random) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (random.uniform() > probability) continue;
    const double low = problem.lower[i], high = problem.upper[i];
    if (!(high > low)) continue;
    const double y = x[i];
    const double delta1 = (y - low) / (high - low), delta2 = (high - y) / (high - low);
    const double u = random.uniform();
    const double power = 1.0 / (eta + 1.0);
    double deltaq = 0;
    if (u <= 0.5) {
      const double value = 2.0 * u + (1.0 - 2.0 * u) * std::pow(1.0 - delta1, eta + 1.0);
      deltaq = std::pow(value, power) - 1.0;
    } else {
      const double value = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(1.0 - delta2, eta + 1.0);
      deltaq = 1.0 - std::pow(value, power);
    }
    x[i] = std::clamp(y + deltaq * (high - low), low, high);
  }
}

void evaluate(const MultiObjectiveProblem& problem, std::vector<Individual>& individuals, std::size_t first) {
  std::vector<std::vector<double>> x;
  for (std::size_t i = first; i < individuals.size(); ++i) x.push_back(individuals[i].x);
  std::vector<std::vector<double>> objectives(x.size());
  std::vector<Violation> violation(x.size());
  std::vector<std::vector<double>> data(x.size());
  problem.evaluate(x, objectives, violation, data);
  for (std::size_t i = 0; i < x.size(); ++i) {
    Individual& ind = individuals[first + i];
    ind.objectives = std::move(objectives[i]);
    ind.violation = violation[i];
    ind.data = std::move(data[i]);
    // Never let a non-finite value into the sort: it would break the strict weak ordering.
    if (ind.objectives.size() != problem.objective_count) ind.objectives.assign(problem.objective_count, infinity);
    for (double& f : ind.objectives) {
      if (std::isnan(f)) f = infinity;
    }
    // A negative or NaN amount is no measure: infinitely far. An amount at level 0 is not feasible.
    if (!(ind.violation.amount >= 0)) ind.violation.amount = infinity;
    if (ind.violation.feasible() && ind.violation.amount != 0) ind.violation.level = 1;
  }
}

/// Ranks and crowding of the whole set, front by front.
std::vector<std::vector<std::size_t>> rank(std::vector<Individual>& individuals) {
  auto fronts = sort_into_fronts(individuals);
  for (const auto& front : fronts) assign_crowding(individuals, front);
  return fronts;
}

}  // namespace

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool strictly = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] > b[i]) return false;
    if (a[i] < b[i]) strictly = true;
  }
  return strictly;
}

Violation Violation::of(double amount) {
  if (amount == 0) return Violation{};
  return Violation{1, amount > 0 ? amount : infinity};
}

bool constrained_dominates(const Individual& a, const Individual& b) {
  const bool a_feasible = a.violation.feasible(), b_feasible = b.violation.feasible();
  if (a_feasible && !b_feasible) return true;
  if (!a_feasible && b_feasible) return false;
  if (!a_feasible) return a.violation < b.violation;
  return dominates(a.objectives, b.objectives);
}

std::vector<std::vector<std::size_t>> sort_into_fronts(std::vector<Individual>& individuals) {
  const std::size_t n = individuals.size();
  std::vector<std::vector<std::size_t>> dominated_by(n);  // S_p: whom p dominates
  std::vector<std::size_t> domination_count(n, 0);        // n_p: how many dominate p
  std::vector<std::vector<std::size_t>> fronts(1);
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t q = p + 1; q < n; ++q) {
      if (constrained_dominates(individuals[p], individuals[q])) {
        dominated_by[p].push_back(q);
        ++domination_count[q];
      } else if (constrained_dominates(individuals[q], individuals[p])) {
        dominated_by[q].push_back(p);
        ++domination_count[p];
      }
    }
  }
  for (std::size_t p = 0; p < n; ++p) {
    if (domination_count[p] == 0) {
      individuals[p].rank = 0;
      fronts[0].push_back(p);
    }
  }
  for (std::size_t f = 0; !fronts[f].empty(); ++f) {
    std::vector<std::size_t> next;
    for (std::size_t p : fronts[f]) {
      for (std::size_t q : dominated_by[p]) {
        if (--domination_count[q] == 0) {
          individuals[q].rank = f + 1;
          next.push_back(q);
        }
      }
    }
    fronts.push_back(std::move(next));
  }
  fronts.pop_back();  // the empty one that ended the loop
  return fronts;
}

void assign_crowding(std::vector<Individual>& individuals, const std::vector<std::size_t>& front) {
  if (front.empty()) return;
  for (std::size_t i : front) individuals[i].crowding = 0;
  const std::size_t m = individuals[front.front()].objectives.size();
  std::vector<std::size_t> order(front);
  for (std::size_t k = 0; k < m; ++k) {
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return individuals[a].objectives[k] < individuals[b].objectives[k]; });
    const double low = individuals[order.front()].objectives[k], high = individuals[order.back()].objectives[k];
    individuals[order.front()].crowding = infinity;
    individuals[order.back()].crowding = infinity;
    const double range = high - low;
    if (!(range > 0) || !std::isfinite(range)) continue;
    for (std::size_t j = 1; j + 1 < order.size(); ++j) {
      individuals[order[j]].crowding +=
          (individuals[order[j + 1]].objectives[k] - individuals[order[j - 1]].objectives[k]) / range;
    }
  }
}

Nsga2Result run_nsga2(const MultiObjectiveProblem& problem, const Nsga2Settings& settings) {
  const std::size_t n = problem.lower.size();
  if (n == 0 || problem.upper.size() != n || !problem.evaluate || problem.objective_count == 0) {
    throw std::invalid_argument("run_nsga2: the problem needs bounds for at least one variable, objectives and an evaluator");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(problem.lower[i] <= problem.upper[i]) || !std::isfinite(problem.lower[i]) || !std::isfinite(problem.upper[i])) {
      throw std::invalid_argument("run_nsga2: each variable needs finite bounds with lower <= upper");
    }
  }
  const std::size_t size = std::max<std::size_t>(4, settings.population + settings.population % 2);
  const double mutation_probability = settings.mutation_probability < 0 ? 1.0 / static_cast<double>(n) : settings.mutation_probability;
  Random random(settings.seed);
  Nsga2Result result;
  auto cancelled = [&] { return settings.cancel != nullptr && settings.cancel->load(); };

  std::vector<Individual> population(size);
  for (auto& ind : population) {
    ind.x.resize(n);
    for (std::size_t i = 0; i < n; ++i) ind.x[i] = random.uniform(problem.lower[i], problem.upper[i]);
  }
  evaluate(problem, population, 0);
  result.evaluations = size;
  rank(population);

  for (std::size_t generation = 0; generation < settings.generations && !cancelled(); ++generation) {
    // Offspring by tournament, crossover and mutation, appended to the parents (R = P ∪ Q).
    std::vector<Individual> combined = population;
    combined.reserve(2 * size);
    while (combined.size() < 2 * size) {
      Individual a, b;
      a.x = tournament(population, random).x;
      b.x = tournament(population, random).x;
      simulated_binary_crossover(a.x, b.x, problem, settings, random);
      polynomial_mutation(a.x, problem, mutation_probability, settings.mutation_eta, random);
      polynomial_mutation(b.x, problem, mutation_probability, settings.mutation_eta, random);
      combined.push_back(std::move(a));
      combined.push_back(std::move(b));
    }
    evaluate(problem, combined, size);
    result.evaluations += size;
    if (cancelled()) break;  // offspring cut short by the cancel: keep the last complete population
    // Elitist survival: whole fronts while they fit, then the least crowded of the next one.
    const auto fronts = rank(combined);
    std::vector<Individual> next;
    next.reserve(size);
    for (const auto& front : fronts) {
      if (next.size() + front.size() <= size) {
        for (std::size_t i : front) next.push_back(combined[i]);
        continue;
      }
      std::vector<std::size_t> last(front);
      std::stable_sort(last.begin(), last.end(), [&](std::size_t a, std::size_t b) { return crowded_better(combined[a], combined[b]); });
      for (std::size_t j = 0; next.size() < size; ++j) next.push_back(combined[last[j]]);
      break;
    }
    population = std::move(next);
    rank(population);  // crowding within the survivors, for the next tournaments
    result.generations_run = generation + 1;
    if (settings.progress) settings.progress(generation + 1, settings.generations);
  }
  result.cancelled = result.generations_run < settings.generations || cancelled();
  result.population = std::move(population);
  return result;
}

std::vector<Individual> pareto_front(const std::vector<Individual>& individuals) {
  std::vector<Individual> feasible;
  for (const auto& ind : individuals) {
    if (ind.violation.feasible()) feasible.push_back(ind);
  }
  std::vector<Individual> front;
  if (!feasible.empty() && std::all_of(feasible.begin(), feasible.end(), [](const Individual& i) { return i.objectives.size() == 2; })) {
    // Two objectives: sorted by (f1, f2), a point is on the front when its f2 is below every f2 before it.
    std::stable_sort(feasible.begin(), feasible.end(), [](const Individual& a, const Individual& b) { return a.objectives < b.objectives; });
    double best_f2 = infinity;
    for (auto& ind : feasible) {
      if (ind.objectives[1] < best_f2) {
        best_f2 = ind.objectives[1];
        ind.rank = 0;
        front.push_back(std::move(ind));
      }
    }
    return front;
  }
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < feasible.size() && !dominated; ++j) {
      dominated = j != i && dominates(feasible[j].objectives, feasible[i].objectives);
    }
    const bool duplicate = std::any_of(front.begin(), front.end(), [&](const Individual& f) { return f.objectives == feasible[i].objectives; });
    if (!dominated && !duplicate) front.push_back(feasible[i]);
  }
  std::sort(front.begin(), front.end(), [](const Individual& a, const Individual& b) { return a.objectives < b.objectives; });
  for (auto& ind : front) ind.rank = 0;
  return front;
}

double hypervolume_2d(const std::vector<Individual>& front, double reference_f1, double reference_f2) {
  std::vector<std::pair<double, double>> points;
  for (const auto& ind : front) {
    if (ind.objectives.size() >= 2 && ind.objectives[0] < reference_f1 && ind.objectives[1] < reference_f2) {
      points.emplace_back(ind.objectives[0], ind.objectives[1]);
    }
  }
  std::sort(points.begin(), points.end());
  double area = 0, ceiling = reference_f2;
  for (const auto& [f1, f2] : points) {
    if (f2 >= ceiling) continue;  // dominated by a point to its left
    // Each non-dominated point adds the strip from its f1 to the reference, between its f2 and the ceiling.
    area += (reference_f1 - f1) * (ceiling - f2);
    ceiling = f2;
  }
  return area;
}

}  // namespace gerotor
