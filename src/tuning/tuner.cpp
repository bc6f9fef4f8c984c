#include "navtune/tuning/tuner.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/core/parallel.hpp"
#include "navtune/core/rng.hpp"
#include "navtune/core/version.hpp"
#include "navtune/eval/statistics.hpp"
#include "navtune/filter/checkpoint.hpp"
#include "navtune/log/csv_reader.hpp"
#include "navtune/log/table_file.hpp"
#include "navtune/parallel/bytes.hpp"
#include "navtune/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

namespace navtune::tuning {
namespace {

constexpr std::size_t kQ = 0, kP0 = kStateSize, kScale = 2 * kStateSize;

std::string line_of(const std::vector<std::string>& fields) {
  std::string line;
  for (const auto& f : fields) line.append(line.empty() ? "" : ",").append(f);
  return line;
}

std::string read_whole_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw IoError("cannot read " + file.string());
  return text.str();
}

std::string format_line(const Evaluation& e, std::size_t names, std::size_t measures) {
  std::string line = std::to_string(e.candidate) + "," + shortest(e.period) + "," + shortest(e.value) + "," +
                     (e.gradient.empty() ? "0" : "1");
  for (double v : e.x) line += "," + shortest(v);
  for (std::size_t i = 0; i < names; ++i) line += "," + (e.gradient.empty() ? std::string() : shortest(e.gradient[i]));
  for (std::size_t k = 0; k < measures; ++k) line += "," + shortest(e.measures[k]);
  for (std::size_t k = 0; k < measures; ++k)
    for (std::size_t i = 0; i < names; ++i)
      line += "," + (e.gradient.empty() ? std::string() : shortest(e.measure_gradients[k][i]));
  return line + "\n";
}

}  // namespace

// --- ParameterSpace ---

ParameterSpace::ParameterSpace(const FilterParameters& base, const std::vector<FreeGroup>& groups,
                               const filter::MeasurementStream& stream,
                               const std::map<std::string, double>& start_values)
    : base_(base) {
  const std::vector<double> flat = to_vector(base);
  auto add = [&](const std::string& name, std::size_t index, const FreeGroup& g, double unit = 1.0) {
    for (const auto& f : free_)
      if (f.flat_index == index)
        throw InvalidArgument(f.name == name ? "parameter " + name + " is listed twice"
                                             : name + " and " + f.name + " are the same parameter; free one of them");
    free_.push_back({name, index, g.lower, g.upper, g.log_scale, unit});
  };
  for (const FreeGroup& g : groups) {
    const bool all = g.names.size() == 1 && g.names[0] == "all";
    const bool scale = g.kind == FreeGroup::Kind::MeasurementScale;
    if (scale || g.kind == FreeGroup::Kind::MeasurementVariance) {
      const char* key = scale ? "measurement_scale" : "measurement_variance";
      for (std::size_t p = 0; p < stream.parts.size(); ++p) {
        const filter::MeasurementPart& part = stream.parts[p];
        if (!all && std::find(g.names.begin(), g.names.end(), part.name) == g.names.end()) continue;
        if (scale) {
          add("R." + part.name, kScale + p, g);
          continue;
        }
        if (part.per_sample_covariance)
          throw InvalidArgument(std::string(key) + ": R of part '" + part.name +
                                "' varies per sample (its messages' covariances), so no one variance sets it; "
                                "tune its scale under measurement_scale instead");
        // A variance parameter sets every fused entry of the part, so they must share one.
        const double declared = part.indices.empty() ? 0.0 : part.variance[part.indices.front()];
        for (int i : part.indices)
          if (part.variance[i] != declared || !(declared > 0.0))
            throw InvalidArgument(std::string(key) + ": the entries part '" + part.name +
                                  "' fuses have different (or no) declared variances, so one variance cannot set "
                                  "them; tune its scale under measurement_scale instead");
        add("Rvar." + part.name, kScale + p, g, declared);
      }
      for (const auto& n : g.names) {
        if (all) break;
        const bool known =
            std::any_of(stream.parts.begin(), stream.parts.end(), [&](const auto& p) { return p.name == n; });
        if (!known) {
          std::string list;
          for (const auto& p : stream.parts) list += (list.empty() ? "" : ", ") + p.name;
          throw InvalidArgument(std::string(key) + ": no measurement part '" + n + "' (the filter has " + list + ")");
        }
      }
    } else if (g.kind == FreeGroup::Kind::SigmaPoints) {
      for (std::size_t j = 0; j < kSigmaPointParameters.size(); ++j) {
        const std::string name = kSigmaPointParameters[j];
        if (all || std::find(g.names.begin(), g.names.end(), name) != g.names.end())
          add("ukf." + name, kScale + stream.parts.size() + j, g);
      }
    } else {
      const std::size_t offset = g.kind == FreeGroup::Kind::ProcessNoise ? kQ : kP0;
      const std::string prefix = g.kind == FreeGroup::Kind::ProcessNoise ? "Q." : "P0.";
      for (int k = 0; k < kStateSize; ++k) {
        const std::string state(kStateNames[k]);
        if (all || std::find(g.names.begin(), g.names.end(), state) != g.names.end())
          add(prefix + state, offset + static_cast<std::size_t>(k), g);
      }
    }
  }
  // Start values given by name, then inside the bounds (a value outside them is moved to the
  // nearest bound). A name that is not a free parameter is an error: ignoring it would silently
  // start from the filter's own value (a typo, or a parameter this study does not free).
  for (const auto& start : start_values) {
    const std::string& name = start.first;  // not a structured binding: clang 14 cannot capture one
    if (std::any_of(free_.begin(), free_.end(), [&](const FreeParameter& f) { return f.name == name; })) continue;
    std::string list;
    for (const auto& f : free_) list += (list.empty() ? "" : ", ") + f.name;
    bool exists = false;
    for (int k = 0; k < kStateSize; ++k)
      exists = exists || name == "Q." + std::string(kStateNames[k]) || name == "P0." + std::string(kStateNames[k]);
    for (const auto& part : stream.parts) exists = exists || name == "R." + part.name || name == "Rvar." + part.name;
    for (const char* p : kSigmaPointParameters) exists = exists || name == "ukf." + std::string(p);
    throw UnknownStartValue(name,
                            std::string(exists ? "that parameter is not free in this study" : "no such parameter") +
                                " (the free parameters are " + list + ")");
  }
  std::vector<double> v = flat;
  for (const auto& f : free_) {
    const auto it = start_values.find(f.name);
    const double natural = it != start_values.end() ? it->second : f.value_in(flat);
    v[f.flat_index] = std::clamp(natural, f.lower, f.upper) / f.unit;
  }
  base_ = from_vector(v, base);
}

std::vector<double> ParameterSpace::lower() const {
  std::vector<double> x;
  for (const auto& f : free_) x.push_back(f.log_scale ? std::log(f.lower) : f.lower);
  return x;
}
std::vector<double> ParameterSpace::upper() const {
  std::vector<double> x;
  for (const auto& f : free_) x.push_back(f.log_scale ? std::log(f.upper) : f.upper);
  return x;
}

std::vector<double> ParameterSpace::to_x(const FilterParameters& p) const {
  const std::vector<double> flat = to_vector(p);
  std::vector<double> x;
  for (const auto& f : free_) {
    const double v = f.value_in(flat);
    x.push_back(f.log_scale ? std::log(v) : v);
  }
  return x;
}

FilterParameters ParameterSpace::from_x(const std::vector<double>& x) const {
  std::vector<double> flat = to_vector(base_);
  for (std::size_t i = 0; i < free_.size(); ++i)
    flat[free_[i].flat_index] = (free_[i].log_scale ? std::exp(x[i]) : x[i]) / free_[i].unit;
  return from_vector(flat, base_);
}

std::vector<double> ParameterSpace::gradient_in_x(const std::vector<double>& x,
                                                  const FilterParameters& gradient) const {
  const std::vector<double> g = to_vector(gradient);
  std::vector<double> out(free_.size());
  for (std::size_t i = 0; i < free_.size(); ++i) {
    const double d = g[free_[i].flat_index] / free_[i].unit;  // d f / d v, v = unit * flat value
    out[i] = free_[i].log_scale ? d * std::exp(x[i]) : d;     // d f / d log v = v d f / d v
  }
  return out;
}

// --- TrainingObjective ---

namespace {

// The seeds rank `rank` of `size` replays: i % size == rank (every rank gets a share of a short
// list, and a long one is balanced to within one seed).
std::vector<std::size_t> seeds_of_rank(std::size_t seeds, int rank, int size) {
  std::vector<std::size_t> out;
  for (std::size_t i = static_cast<std::size_t>(rank); i < seeds; i += static_cast<std::size_t>(size)) out.push_back(i);
  return out;
}

}  // namespace

TrainingObjective::TrainingObjective(const sim::ScenarioSpec& scenario, const filter::FilterConfig& filter,
                                     const std::vector<std::uint64_t>& seeds, const ObjectiveOptions& options,
                                     unsigned threads, const parallel::Cluster& cluster, GradientOptions gradient)
    : filter_(filter),
      cluster_(cluster),
      seed_count_(seeds.size()),
      threads_(threads),
      measure_count_(options.measures.size()) {
  if (seeds.empty()) throw InvalidArgument("no training seeds");
  const std::vector<std::size_t> mine = seeds_of_rank(seeds.size(), cluster.rank(), cluster.size());
  std::vector<log::MeasurementLog> logs(mine.size());
  streams_.resize(mine.size());
  // Collective, so that a failure on one rank does not leave the others waiting in an evaluation.
  const std::vector<std::string> plans = parallel::gather_checked(cluster, [&] {
    parallel_for(mine.size(), threads, [&](std::size_t i) {
      logs[i] = sim::simulate(scenario, seeds[mine[i]]);
      streams_[i] = filter::prepare_measurements(filter, logs[i].sensors, logs[i].manifest.transforms);
    });
    for (std::size_t i = 0; i < mine.size(); ++i)
      objectives_.emplace_back(filter, streams_[i], *logs[i].truth, options, gradient);
    if (!mine.empty() && mine.front() == 0) {
      sensors_ = logs.front().sensors;
    } else {  // the first seed is another rank's: its stream gives every rank the parameter layout
      const log::MeasurementLog first = sim::simulate(scenario, seeds.front());
      first_stream_ = std::make_unique<filter::MeasurementStream>(
          filter::prepare_measurements(filter, first.sensors, first.manifest.transforms));
      sensors_ = first.sensors;
    }
    parallel::ByteWriter plan;
    for (const ReplayObjective& o : objectives_) {
      const GradientMemory m = o.planned_memory();
      plan.put(static_cast<std::uint64_t>(m.peak_tape_bytes)).put(static_cast<std::uint64_t>(m.segments));
    }
    return plan.take();
  });
  // Every rank has every seed's plan: the memory reported is the same whatever the ranks.
  memory_.bound_bytes = gradient.tape_memory_bytes;
  for (int r = 0; r < cluster.size(); ++r) {
    parallel::ByteReader in(plans[static_cast<std::size_t>(r)]);
    for (std::size_t k = seeds_of_rank(seeds.size(), r, cluster.size()).size(); k-- > 0;) {
      memory_.peak_tape_bytes = std::max(memory_.peak_tape_bytes, static_cast<std::size_t>(in.get<std::uint64_t>()));
      memory_.segments = std::max(memory_.segments, static_cast<std::size_t>(in.get<std::uint64_t>()));
    }
  }
  memory_.checkpoint_bytes = memory_.segments > 1 ? memory_.segments * sizeof(filter::Checkpoint) : 0;
}

FilterParameters TrainingObjective::base() const { return parameters_of(filter_, stream()); }

GradientMemory TrainingObjective::planned_memory() const { return memory_; }

std::vector<std::vector<double>> TrainingObjective::gather(const FilterParameters& p, bool with_gradient) const {
  std::vector<std::vector<double>> local(objectives_.size());
  const auto replay_mine = [&] {
    parallel_for(objectives_.size(), threads_, [&](std::size_t i) {
      const ReplayOutputs out = objectives_[i].evaluate(p, with_gradient);
      std::vector<double>& v = local[i];
      v.push_back(out.value);
      v.insert(v.end(), out.measures.begin(), out.measures.end());
      if (!with_gradient) return;
      const auto append = [&](const FilterParameters& g) {
        const std::vector<double> flat = to_vector(g);
        v.insert(v.end(), flat.begin(), flat.end());
      };
      append(out.gradient);
      for (const FilterParameters& g : out.measure_gradients) append(g);
    });
  };
  if (!cluster_.distributed()) {
    replay_mine();
    return local;
  }
  // Every rank checks that it evaluates where the root does (the optimisers run on every rank and
  // are deterministic, so a difference means the ranks' builds or inputs differ).
  const std::uint64_t where = fnv1a64(parallel::ByteWriter().put(to_vector(p)).bytes());
  const std::vector<std::string> all = parallel::gather_checked(cluster_, [&] {
    replay_mine();
    parallel::ByteWriter out;
    out.put(where);
    for (const auto& v : local) out.put(v);
    return out.take();
  });
  std::vector<std::vector<double>> by_seed(seed_count_);
  for (int r = 0; r < cluster_.size(); ++r) {
    parallel::ByteReader in(all[static_cast<std::size_t>(r)]);
    if (in.get<std::uint64_t>() != where)
      throw InvalidArgument("MPI: rank " + std::to_string(r) +
                            " evaluated the objective at other parameters than this rank (do the ranks run the same "
                            "navtune on the same inputs?)");
    for (std::size_t i : seeds_of_rank(seed_count_, r, cluster_.size())) by_seed[i] = in.doubles();
  }
  return by_seed;
}

ReplayOutputs TrainingObjective::evaluate(const FilterParameters& p, bool with_gradients) const {
  const std::vector<std::vector<double>> by_seed = gather(p, with_gradients);
  const std::size_t outputs = 1 + measure_count_;
  const std::size_t flat = with_gradients ? parameter_count(p) : 0;
  std::vector<double> sum(outputs * (1 + flat), 0.0);
  for (const auto& seed : by_seed)  // in seed order: independent of the thread and rank counts
    for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += seed[k];
  const double n = static_cast<double>(by_seed.size());
  for (double& s : sum) s /= n;
  ReplayOutputs out;
  out.value = sum[0];
  out.measures.assign(sum.begin() + 1, sum.begin() + static_cast<std::ptrdiff_t>(outputs));
  if (!with_gradients) return out;
  const auto gradient_of = [&](std::size_t output) {
    const auto first = sum.begin() + static_cast<std::ptrdiff_t>(outputs + output * flat);
    return from_vector(std::vector<double>(first, first + static_cast<std::ptrdiff_t>(flat)), p);
  };
  out.gradient = gradient_of(0);
  for (std::size_t k = 0; k < measure_count_; ++k) out.measure_gradients.push_back(gradient_of(1 + k));
  return out;
}

double TrainingObjective::value(const FilterParameters& p) const { return evaluate(p, false).value; }

double TrainingObjective::value_and_gradient(const FilterParameters& p, FilterParameters& gradient) const {
  ReplayOutputs out = evaluate(p, true);
  gradient = std::move(out.gradient);
  return out.value;
}

// --- Consistency constraints ---

std::vector<ConsistencyConstraint> consistency_constraints(const std::vector<Measure>& measures,
                                                           std::size_t training_seeds,
                                                           const std::optional<std::array<double, 2>>& band,
                                                           const std::vector<double>& nis_dof_sums) {
  std::vector<ConsistencyConstraint> out;
  for (std::size_t k = 0; k < measures.size(); ++k) {
    const Measure& m = measures[k];
    if (band) {
      out.push_back({m, eval::Band{(*band)[0], (*band)[1]}});
      continue;
    }
    double terms = static_cast<double>(training_seeds) * static_cast<double>(nees_dof(m));
    if (nees_dof(m) == 0) {
      if (k >= nis_dof_sums.size() || !(nis_dof_sums[k] > 0.0))
        throw InvalidArgument("consistency constraints: the NIS of '" + m.part + "' has no fused entries to band");
      terms = nis_dof_sums[k];
    }
    out.push_back({m, eval::chi2_mean_band(terms, terms)});
  }
  return out;
}

Evaluation evaluation_record(int candidate, double period, const std::vector<double>& x, const ReplayOutputs& out,
                             const ParameterSpace& space, bool with_gradients) {
  Evaluation e{candidate, period, x, out.value, {}, out.measures, {}};
  if (!with_gradients) return e;
  e.gradient = space.gradient_in_x(x, out.gradient);
  for (const FilterParameters& g : out.measure_gradients) e.measure_gradients.push_back(space.gradient_in_x(x, g));
  return e;
}

void add_band_constraints(optim::Problem& problem, const std::vector<ConsistencyConstraint>& constraints,
                          std::function<Evaluation(const std::vector<double>&, bool)> evaluation_at) {
  const auto shared = std::make_shared<decltype(evaluation_at)>(std::move(evaluation_at));
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    for (const bool lower : {true, false}) {
      const double edge = std::log(lower ? constraints[k].band.lower : constraints[k].band.upper);
      const double sign = lower ? -1.0 : 1.0;
      problem.constraints.push_back([shared, k, edge, sign](const std::vector<double>& x, std::vector<double>* grad) {
        const Evaluation e = (*shared)(x, grad != nullptr);
        const double m = e.measures[k];
        if (grad) {
          grad->resize(x.size());
          for (std::size_t i = 0; i < x.size(); ++i) (*grad)[i] = sign * e.measure_gradients[k][i] / m;
        }
        return sign * (std::log(m) - edge);
      });
    }
  }
}

// --- EvaluationLog ---

EvaluationLog::EvaluationLog(const std::filesystem::path& file, std::vector<std::string> names, std::string hash,
                             bool resume, const parallel::Cluster& cluster, std::vector<std::string> measures)
    : file_(file), writes_(cluster.is_root()), names_(std::move(names)), measures_(std::move(measures)) {
  namespace fs = std::filesystem;
  std::string header = "candidate,period,value,has_gradient";
  for (const auto& n : names_) header += ",x:" + n;
  for (const auto& n : names_) header += ",g:" + n;
  for (const auto& m : measures_) header += ",m:" + m;
  for (const auto& m : measures_)
    for (const auto& n : names_) header += ",gm:" + m + ":" + n;
  const std::string comment = "# navtune " + std::string(kVersion) + " evaluations; inputs " + hash;
  // The root reads the file (if any) and every rank parses the same text.
  const std::string found = parallel::broadcast_checked(cluster, [&] {
    parallel::ByteWriter out;
    const bool present = fs::exists(file);
    if (present && !resume)
      throw IoError(file.string() + " exists: resume the run with --resume, or choose another --out");
    out.put(std::uint8_t{present});
    if (present) out.put(read_whole_file(file));
    return out.take();
  });
  parallel::ByteReader in(found);
  const bool exists = in.get<std::uint8_t>() != 0;
  if (exists) {
    // Only complete lines count: a last line without its '\n' was cut short by an interruption
    // (a torn number that still parses would otherwise make the resumed run diverge). Every
    // complete line must parse in full; one that does not is corruption, not a tear.
    log::CsvOptions options;
    options.preamble_lines = 1;
    options.complete_lines_only = true;
    const log::CsvFile csv = log::parse_csv_text(in.text(), file.string(), options);
    if (csv.preamble.empty()) {
      // Killed before its first line was complete: nothing was recorded.
    } else {
      const std::string& first = csv.preamble.front();
      if (first.rfind("# navtune", 0) != 0 || first.find("inputs " + hash) == std::string::npos)
        throw DataError(
            file.string(), 1,
            "this evaluation log belongs to other inputs (study, scenario or filter changed); start a new run");
      const std::string found = csv.header.empty() ? std::string() : line_of(csv.header);
      if (!csv.header.empty() && found != header)
        throw DataError(file.string(), 2, "the free parameters differ from this study's; start a new run");
    }
    const std::size_t n = names_.size();
    // An objective may be infinite or NaN where the filter diverged: shortest() writes those as
    // inf and nan, and they are read back as such (every other field must be a finite number).
    const auto value_at = [&](const log::CsvRecord& r, std::size_t column) { return csv.value(r, column); };
    for (const log::CsvRecord& r : csv.records) {
      Evaluation e;
      const std::uint64_t candidate = csv.count(r, 0);
      if (candidate > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
        csv.fail(r, "column 'candidate': " + r.fields[0] + " is out of range");
      e.candidate = static_cast<int>(candidate);
      e.period = csv.number(r, 1);
      e.value = value_at(r, 2);
      const std::uint64_t has_gradient = csv.count(r, 3);
      if (has_gradient > 1) csv.fail(r, "column 'has_gradient': expected 0 or 1, found '" + r.fields[3] + "'");
      for (std::size_t i = 0; i < n; ++i) e.x.push_back(csv.number(r, 4 + i));
      const std::size_t measures_at = 4 + 2 * n, measure_gradients_at = measures_at + measures_.size();
      for (std::size_t k = 0; k < measures_.size(); ++k) e.measures.push_back(value_at(r, measures_at + k));
      const auto gradient_field = [&](std::size_t column) {
        if (!has_gradient && !r.fields[column].empty()) csv.fail(r, "a gradient entry on a row without a gradient");
        return has_gradient ? value_at(r, column) : 0.0;
      };
      for (std::size_t i = 0; i < n; ++i) {
        const double g = gradient_field(4 + n + i);
        if (has_gradient) e.gradient.push_back(g);
      }
      for (std::size_t k = 0; k < measures_.size() && has_gradient; ++k) e.measure_gradients.emplace_back(n);
      for (std::size_t k = 0; k < measures_.size(); ++k)
        for (std::size_t i = 0; i < n; ++i) {
          const double g = gradient_field(measure_gradients_at + k * n + i);
          if (has_gradient) e.measure_gradients[k][i] = g;
        }
      index_[{e.candidate, e.x}] = records_.size();
      records_.push_back(std::move(e));
    }
    // Rewrite the complete records (atomically) so that a torn last line does not stay behind.
    std::string text = comment + "\n" + header + "\n";
    for (const auto& e : records_) text += format_line(e, names_.size(), measures_.size());
    if (writes_) log::write_text_file_atomically(file, text);
  }
  if (!writes_) return;
  if (!exists) {
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
    // A process killed while it replaced this log left only its partial copy: that goes too.
    log::remove_stale_partials(file);
  }
  out_ = std::fopen(file.string().c_str(), exists ? "a" : "w");
  if (!out_) throw IoError("cannot write " + file.string());
  if (!exists) {
    std::fprintf(out_, "%s\n%s\n", comment.c_str(), header.c_str());
    std::fflush(out_);
  }
}

EvaluationLog::~EvaluationLog() {
  if (out_) std::fclose(out_);
}

const Evaluation* EvaluationLog::find(int candidate, const std::vector<double>& x, bool need_gradient) const {
  const auto it = index_.find({candidate, x});
  if (it == index_.end()) return nullptr;
  const Evaluation& e = records_[it->second];
  if (need_gradient && e.gradient.empty()) return nullptr;
  return &e;
}

void EvaluationLog::append(const Evaluation& e) {
  const std::string line = format_line(e, names_.size(), measures_.size());
  if (writes_ && (std::fputs(line.c_str(), out_) < 0 || std::fflush(out_) != 0))
    throw IoError("cannot append to " + file_.string());
  const auto key = std::make_pair(e.candidate, e.x);
  const auto it = index_.find(key);
  if (it == index_.end() || (records_[it->second].gradient.empty() && !e.gradient.empty())) {
    index_[key] = records_.size();
  }
  records_.push_back(e);
}

}  // namespace navtune::tuning
