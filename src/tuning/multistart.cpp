#include "navtune/tuning/multistart.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/core/rng.hpp"
#include "navtune/parallel/bytes.hpp"
#include "navtune/tuning/tuner.hpp"

#include <algorithm>
#include <cmath>

namespace navtune::tuning {
namespace {

// The elasticities at `x`, or why there are none ("" when there are).
std::string elasticities_at(const optim::Problem& problem, const std::vector<FreeParameter>& parameters,
                            const std::vector<double>& x, std::vector<double>& out) {
  std::vector<double> g;
  const double value = problem.objective(x, &g);
  if (!std::isfinite(value) || value == 0.0) return "the objective there is " + shortest(value);
  out = elasticities(parameters, x, value, g);
  return "";
}

// Screens at the configured start and at the first start's optimum: fills outcome.screening (or
// screening_note) with every parameter's elasticities, flagging the flat ones. Reported only:
// an exploratory start must be free to move a parameter that is flat here (a plateau is flat
// until it falls).
void screen(const optim::Problem& problem, const std::vector<FreeParameter>& parameters, const Screening& screening,
            const std::vector<double>& first_optimum, SearchOutcome& outcome) {
  if (!(screening.elasticity_below > 0.0)) return;
  if (!problem.has_gradient) {
    outcome.screening_note = "not applied: screening needs the exact gradient, which this optimiser does not use";
    return;
  }
  std::vector<double> at_start, at_optimum;
  std::string why = elasticities_at(problem, parameters, problem.start, at_start);
  if (why.empty()) why = elasticities_at(problem, parameters, first_optimum, at_optimum);
  if (!why.empty()) {
    outcome.screening_note = "not applied: " + why;
    return;
  }
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const bool flat = std::max(std::abs(at_start[i]), std::abs(at_optimum[i])) < screening.elasticity_below;
    outcome.screening.push_back({parameters[i].name, at_start[i], at_optimum[i], flat});
  }
}

}  // namespace

std::vector<bool> log_scales(const std::vector<FreeParameter>& parameters) {
  std::vector<bool> log;
  for (const auto& p : parameters) log.push_back(p.log_scale);
  return log;
}

std::vector<double> elasticities(const std::vector<FreeParameter>& parameters, const std::vector<double>& x,
                                 double value, const std::vector<double>& gradient) {
  if (x.size() != parameters.size())
    throw InvalidArgument("elasticities: the gradient, point and parameters differ in size");
  return optim::elasticities(log_scales(parameters), x, value, gradient);
}

std::vector<std::vector<double>> perturbed_starts(const optim::Problem& problem,
                                                  const std::vector<FreeParameter>& parameters,
                                                  const MultiStart& starts) {
  RngStream rng(starts.seed, "multistart");
  std::vector<std::vector<double>> out;
  for (int k = 1; k < starts.count; ++k) {
    std::vector<double> x = problem.start;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double unit = parameters[i].log_scale ? 1.0 : 0.1 * (problem.upper[i] - problem.lower[i]);
      x[i] = std::clamp(x[i] + starts.spread * unit * rng.normal(), problem.lower[i], problem.upper[i]);
    }
    out.push_back(std::move(x));
  }
  return out;
}

namespace {

void put_start(parallel::ByteWriter& out, const StartOutcome& s) {
  const optim::Result& r = s.result;
  out.put(s.origin).put(s.start).put(r.x).put(r.value).put(std::uint8_t{r.success}).put(std::uint8_t{r.converged});
  out.put(r.criterion).put(r.status).put(r.iterations).put(r.evaluations).put(r.plateau_stalls).put(r.plateau_escapes);
  const optim::Stationarity& st = r.stationarity;
  std::vector<double> bounds(st.bound.begin(), st.bound.end());
  out.put(st.elasticities).put(bounds).put(st.largest).put(st.largest_index).put(std::uint8_t{st.from_differences});
  out.put(s.constraint_violation);
}

StartOutcome get_start(parallel::ByteReader& in) {
  StartOutcome s;
  s.origin = in.text();
  s.start = in.doubles();
  optim::Result& r = s.result;
  r.x = in.doubles();
  r.value = in.get<double>();
  r.success = in.get<std::uint8_t>() != 0;
  r.converged = in.get<std::uint8_t>() != 0;
  r.criterion = in.text();
  r.status = in.text();
  r.iterations = in.get<int>();
  r.evaluations = in.get<int>();
  r.plateau_stalls = in.get<int>();
  r.plateau_escapes = in.get<int>();
  optim::Stationarity& st = r.stationarity;
  st.elasticities = in.doubles();
  for (double b : in.doubles()) st.bound.push_back(static_cast<int>(b));
  st.largest = in.get<double>();
  st.largest_index = in.get<int>();
  st.from_differences = in.get<std::uint8_t>() != 0;
  s.constraint_violation = in.get<double>();
  return s;
}

// One start to its end.
StartOutcome run_start(const optim::Problem& problem, const std::string& origin, const std::vector<double>& start,
                       const optim::Settings& settings, const optim::Observer& observer) {
  optim::Problem p = problem;
  p.start = start;
  StartOutcome s{origin, start, optim::minimise(p, settings, observer)};
  for (const optim::Function& g : problem.constraints) {
    const double v = g(s.result.x, nullptr);
    s.constraint_violation = std::isnan(v) ? v : std::max(s.constraint_violation, v);
    if (std::isnan(v)) break;
  }
  return s;
}

// Starts `first`, `first + 1`, ... spread over the ranks (see StartSpread), in order on every rank.
std::vector<StartOutcome> run_spread(const StartSpread& spread, std::size_t first, std::size_t count,
                                     const std::function<StartOutcome(std::size_t)>& run) {
  const parallel::Cluster& cluster = *spread.cluster;
  const auto size = static_cast<std::size_t>(cluster.size()), rank = static_cast<std::size_t>(cluster.rank());
  const std::vector<std::string> all = parallel::gather_checked(cluster, [&] {
    parallel::ByteWriter out;
    for (std::size_t k = rank; k < count; k += size) {
      if (spread.begin) spread.begin(first + k);
      put_start(out, run(first + k));
      out.put(spread.finish ? spread.finish(first + k) : std::string());
    }
    return out.take();
  });
  std::vector<parallel::ByteReader> readers;
  for (const auto& bytes : all) readers.emplace_back(bytes);
  std::vector<StartOutcome> outcomes;
  for (std::size_t k = 0; k < count; ++k) {
    parallel::ByteReader& in = readers[k % size];
    outcomes.push_back(get_start(in));
    const std::string extra = in.text();
    if (spread.merge) spread.merge(first + k, extra);
  }
  return outcomes;
}

}  // namespace

SearchOutcome search(const optim::Problem& problem, const std::vector<FreeParameter>& parameters,
                     const std::vector<std::vector<double>>& warm, const Screening& screening, const MultiStart& starts,
                     const optim::Settings& settings, const optim::Observer& observer, const StartSpread* spread) {
  if (parameters.size() != problem.start.size())
    throw InvalidArgument("search: the parameters and the start point differ in size");
  if (starts.count < 1) throw InvalidArgument("starts.count must be at least 1");
  SearchOutcome outcome;
  optim::Problem scaled = problem;
  scaled.log_scaled = log_scales(parameters);
  // The configured start first (on every rank: the screening reports its optimum).
  if (spread && spread->begin) spread->begin(0);
  outcome.starts.push_back(run_start(scaled, "configured", scaled.start, settings, observer));
  if (spread && spread->merge) spread->merge(0, spread->finish ? spread->finish(0) : std::string());
  screen(scaled, parameters, screening, outcome.starts[0].result.x, outcome);

  std::vector<std::pair<std::string, std::vector<double>>> points;
  for (const auto& w : warm) points.push_back({"warm", w});
  for (auto& p : perturbed_starts(scaled, parameters, starts)) points.push_back({"perturbed", std::move(p)});
  const auto run = [&](std::size_t i) {
    return run_start(scaled, points[i - 1].first, points[i - 1].second, settings, observer);
  };
  if (spread) {
    for (auto& s : run_spread(*spread, 1, points.size(), run)) outcome.starts.push_back(std::move(s));
  } else {
    for (std::size_t i = 1; i <= points.size(); ++i) outcome.starts.push_back(run(i));
  }
  // A feasible start beats any infeasible one; among equals in that, the lowest objective.
  for (std::size_t i = 1; i < outcome.starts.size(); ++i) {
    const StartOutcome &candidate = outcome.starts[i], &chosen = outcome.starts[outcome.chosen];
    const double v = candidate.result.value, best = chosen.result.value;
    if (candidate.feasible() != chosen.feasible()) {
      if (candidate.feasible()) outcome.chosen = i;
      continue;
    }
    if (v < best || (std::isnan(best) && !std::isnan(v))) outcome.chosen = i;
  }
  return outcome;
}

optim::Result SearchOutcome::chosen_with_totals() const {
  optim::Result r = best().result;
  r.iterations = r.evaluations = 0;
  for (const auto& s : starts) {
    r.iterations += s.result.iterations;
    r.evaluations += s.result.evaluations;
  }
  return r;
}

std::string convergence_summary(const SearchOutcome& outcome) {
  const StartOutcome& b = outcome.best();
  std::size_t converged = 0;
  for (const auto& s : outcome.starts) converged += s.result.converged ? 1 : 0;
  std::string text = b.result.converged ? "converged" : "did not converge";
  if (outcome.starts.size() > 1)
    text += " (best of " + std::to_string(outcome.starts.size()) + " starts, start " + std::to_string(outcome.chosen) +
            "; " + std::to_string(converged) + " of them converged)";
  return text;
}

}  // namespace navtune::tuning
