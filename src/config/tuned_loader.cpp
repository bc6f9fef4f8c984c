#include "navtune/config/tuned_loader.hpp"

#include "navtune/core/limits.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/core/state.hpp"
#include "navtune/tuning/parameters.hpp"

#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <regex>

namespace navtune::config {
namespace {

// A free parameter's name as `navtune tune` writes it: Q.<state>, P0.<state>, R.<part> or
// Rvar.<part>, a part being an input (pose1) or an IMU input's part (imu0.orientation).
bool known_parameter(const std::string& name) {
  for (const char* p : tuning::kSigmaPointParameters)
    if (name == "ukf." + std::string(p)) return true;
  for (const char* prefix : {"Q.", "P0."})
    if (name.rfind(prefix, 0) == 0)
      return std::find(kStateNames.begin(), kStateNames.end(), name.substr(std::strlen(prefix))) != kStateNames.end();
  for (const char* prefix : {"R.", "Rvar."}) {
    if (name.rfind(prefix, 0) != 0) continue;
    static const std::regex part(
        R"(^(imu[0-9]+\.(orientation|angular_velocity|linear_acceleration)|(twist|pose)[0-9]+)$)");
    return std::regex_match(name.substr(std::strlen(prefix)), part);
  }
  return false;
}

std::array<double, 6> read_axes(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  r.expect_map(n, key, {"x", "y", "z", "roll", "pitch", "yaw"});
  std::array<double, 6> v{};
  const char* axes[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int k = 0; k < 6; ++k) v[k] = r.require_double(n, key, axes[k]);
  return v;
}

}  // namespace

namespace {

// `starts` and `screening` (both formats; absent in records written before navtune recorded them).
void read_search(const YamlReader& r, const YAML::Node& root, tuning::SearchRecord& s) {
  if (const YAML::Node st = root["starts"]; st.IsDefined()) {
    r.expect_map(st, "starts", {"chosen", "runs"});
    const YAML::Node runs = st["runs"];
    if (!runs.IsSequence() || runs.size() == 0) r.fail(runs.IsDefined() ? runs : st, "starts.runs", "expected a list");
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::string key = "starts.runs[" + std::to_string(i) + "]";
      r.expect_map(runs[i], key, {"origin", "value", "converged", "criterion", "iterations", "evaluations", "status"});
      tuning::SearchRecord::Start x;
      x.origin = r.get_string(runs[i], key, "origin", "");
      x.value = r.require_double(runs[i], key, "value");
      x.converged = r.get_bool(runs[i], key, "converged", false);
      x.criterion = r.get_string(runs[i], key, "criterion", "");
      x.iterations = static_cast<int>(r.get_uint(runs[i], key, "iterations", 0, 0, limits::kMaxIterations));
      x.evaluations = static_cast<int>(r.get_uint(runs[i], key, "evaluations", 0, 0, limits::kMaxEvaluations));
      x.status = r.get_string(runs[i], key, "status", "");
      s.starts.push_back(x);
    }
    s.chosen_start = static_cast<int>(r.get_uint(st, "starts", "chosen", 0, 0, runs.size() - 1));
  }
  const YAML::Node sc = root["screening"];
  if (!sc.IsDefined() || (sc.IsScalar() && sc.Scalar() == "off")) return;
  r.expect_map(sc, "screening", {"elasticity_below", "note", "parameters"});
  s.elasticity_below = r.require_double(sc, "screening", "elasticity_below", Range::positive());
  s.screening_note = r.get_string(sc, "screening", "note", "");
  if (const YAML::Node ps = sc["parameters"]; ps.IsDefined()) {
    if (!ps.IsMap()) r.fail(ps, "screening.parameters", "expected a mapping of parameter names");
    for (const auto& kv : ps) {
      const std::string key = "screening.parameters." + kv.first.Scalar();
      // `frozen`: records written while screening held flat parameters in the other starts.
      r.expect_map(kv.second, key, {"at_start", "at_first_optimum", "flat", "frozen"});
      s.screening.push_back({kv.first.Scalar(), r.require_double(kv.second, key, "at_start"),
                             r.require_double(kv.second, key, "at_first_optimum"),
                             r.get_bool(kv.second, key, "flat", r.get_bool(kv.second, key, "frozen", false))});
    }
  }
}

eval::Verdict read_verdict(const YamlReader& r, const YAML::Node& map, const std::string& path) {
  const YAML::Node n = map["verdict"];
  const auto v = n.IsScalar() ? eval::verdict_from_name(n.Scalar()) : std::nullopt;
  if (!v) r.fail(n.IsDefined() ? n : map, path + ".verdict", "expected untested, pass, low, high or fail");
  return *v;
}

eval::Band read_band(const YamlReader& r, const YAML::Node& map, const std::string& path) {
  const YAML::Node n = map["band"];
  if (!n.IsSequence() || n.size() != 2) r.fail(n.IsDefined() ? n : map, path + ".band", "expected [lower, upper]");
  return {r.as_double(n[0], path + ".band[0]"), r.as_double(n[1], path + ".band[1]")};
}

std::vector<tuning::TunedRecord::Constraint> read_constraints(const YamlReader& r, const YAML::Node& st) {
  if (!st.IsMap()) r.fail(st, "subject_to", "expected a mapping of measures (nees_horizontal, nis_pose0, ...)");
  std::vector<tuning::TunedRecord::Constraint> out;
  for (const auto& kv : st) {
    const std::string measure = kv.first.Scalar();
    const YAML::Node c = kv.second;
    const std::string path = "subject_to." + measure;
    if (measure != "nees_horizontal" && measure != "nees_pose" &&
        (measure.rfind("nis_", 0) != 0 || measure.size() == 4))
      r.fail(kv.first, path, "unknown measure; expected nees_horizontal, nees_pose or nis_<part>");
    r.expect_map(c, path, {"band", "training", "satisfied"});
    tuning::TunedRecord::Constraint k;
    k.measure = measure;
    k.band = read_band(r, c, path);
    k.training = r.require_double(c, path, "training", Range::non_negative());
    k.satisfied = r.get_bool(c, path, "satisfied", false);
    out.push_back(k);
  }
  return out;
}

std::vector<double> read_numbers(const YamlReader& r, const YAML::Node& map, const std::string& path, const char* key) {
  const YAML::Node n = map[key];
  if (!n.IsSequence()) r.fail(n.IsDefined() ? n : map, path + "." + key, "expected a list of numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i)
    v.push_back(r.as_double(n[i], path + "." + key + "[" + std::to_string(i) + "]"));
  return v;
}

eval::ComponentResult read_component(const YamlReader& r, const std::string& name, const YAML::Node& n,
                                     const std::string& path, std::size_t lags) {
  r.expect_map(n, path,
               {"samples", "skipped", "mean_sigma", "mean_limit", "mean", "rho", "rho_limit", "ljung_box",
                "ljung_box_limit", "whiteness"});
  eval::ComponentResult x;
  x.component = name;
  x.samples = r.get_uint(n, path, "samples", 0, 0, UINT64_MAX);
  x.skipped = r.get_uint(n, path, "skipped", 0, 0, UINT64_MAX);
  x.mean_sigma = r.require_double(n, path, "mean_sigma");
  x.mean_limit = r.require_double(n, path, "mean_limit", Range::non_negative());
  const auto verdict_at = [&](const char* key) {
    const YAML::Node v = n[key];
    const auto parsed = v.IsScalar() ? eval::verdict_from_name(v.Scalar()) : std::nullopt;
    if (!parsed) r.fail(v.IsDefined() ? v : n, path + "." + key, "expected untested, pass, low, high or fail");
    return *parsed;
  };
  x.mean = verdict_at("mean");
  x.rho = read_numbers(r, n, path, "rho");
  x.rho_limit = read_numbers(r, n, path, "rho_limit");
  if (x.rho.size() != x.rho_limit.size() || (!x.rho.empty() && x.rho.size() != lags))
    r.fail(n["rho"], path + ".rho", "expected one value per lag in rho and rho_limit");
  x.ljung_box = r.require_double(n, path, "ljung_box", Range::non_negative());
  x.ljung_box_limit = r.require_double(n, path, "ljung_box_limit", Range::non_negative());
  x.whiteness = verdict_at("whiteness");
  return x;
}

// `consistency` (both formats; absent in records written before navtune recorded it).
std::optional<eval::Consistency> read_consistency(const YamlReader& r, const YAML::Node& root) {
  const YAML::Node c = root["consistency"];
  if (!c.IsDefined()) return std::nullopt;
  r.expect_map(c, "consistency", {"verdict", "runs", "lags", "innovations", "inputs", "nees"});
  eval::Consistency out;
  out.verdict = read_verdict(r, c, "consistency");
  out.runs = r.get_uint(c, "consistency", "runs", 0, 0, limits::kMaxSeeds);
  out.lags = static_cast<int>(r.get_uint(c, "consistency", "lags", eval::kDefaultLags, 1, 100));
  out.innovations = r.get_bool(c, "consistency", "innovations", false);
  const YAML::Node inputs = c["inputs"];
  if (!inputs.IsMap()) r.fail(inputs.IsDefined() ? inputs : c, "consistency.inputs", "expected a mapping of parts");
  for (const auto& kv : inputs) {
    const std::string path = "consistency.inputs." + kv.first.Scalar();
    r.expect_map(kv.second, path, {"verdict", "nis", "components"});
    eval::InputResult in;
    in.name = kv.first.Scalar();
    in.verdict = read_verdict(r, kv.second, path);
    const YAML::Node nis = kv.second["nis"];
    const std::string np = path + ".nis";
    r.expect_map(nis, np, {"mean", "dof_sum", "updates", "rejected", "band", "verdict"});
    in.nis.mean = r.require_double(nis, np, "mean", Range::non_negative());
    in.nis.dof_sum = r.get_uint(nis, np, "dof_sum", 0, 0, UINT64_MAX);
    in.nis.updates = r.get_uint(nis, np, "updates", 0, 0, UINT64_MAX);
    in.nis.rejected = r.get_uint(nis, np, "rejected", 0, 0, in.nis.updates);
    in.nis.band = read_band(r, nis, np);
    in.nis.verdict = read_verdict(r, nis, np);
    if (const YAML::Node comps = kv.second["components"]; comps.IsDefined()) {
      if (!comps.IsMap()) r.fail(comps, path + ".components", "expected a mapping of state names");
      for (const auto& ck : comps) {
        const std::string name = ck.first.Scalar();
        if (std::find(kStateNames.begin(), kStateNames.end(), name) == kStateNames.end())
          r.fail(ck.first, path + ".components." + name, "expected a state name (x ... az)");
        in.components.push_back(
            read_component(r, name, ck.second, path + ".components." + name, static_cast<std::size_t>(out.lags)));
      }
    }
    out.inputs.push_back(std::move(in));
  }
  if (const YAML::Node nees = c["nees"]; nees.IsDefined()) {
    r.expect_map(nees, "consistency.nees", {"horizontal", "pose"});
    for (const char* block : {"horizontal", "pose"}) {
      const YAML::Node n = nees[block];
      if (!n.IsDefined()) continue;
      const std::string path = std::string("consistency.nees.") + block;
      r.expect_map(n, path, {"dof", "runs", "times", "band", "inside", "below", "above", "verdict"});
      eval::NeesResult e;
      e.block = block;
      e.dof = static_cast<int>(r.get_uint(n, path, "dof", 0, 1, kStateSize));
      e.runs = r.get_uint(n, path, "runs", 0, 0, limits::kMaxSeeds);
      e.times = r.get_uint(n, path, "times", 0, 0, UINT64_MAX);
      e.band = read_band(r, n, path);
      e.inside = r.require_double(n, path, "inside", Range::probability());
      e.below = r.require_double(n, path, "below", Range::probability());
      e.above = r.require_double(n, path, "above", Range::probability());
      e.verdict = read_verdict(r, n, path);
      (e.block == "horizontal" ? out.nees_horizontal : out.nees_pose) = e;
    }
  }
  return out;
}

// The optimizer's outcome and the training objective before and after, which both formats keep.
void read_optimizer_and_objective(const YamlReader& r, const YAML::Node& root,
                                  std::initializer_list<const char*> objective_keys, tuning::TunedRecord& t) {
  const YAML::Node opt = root["optimizer"];
  r.expect_map(opt, "optimizer",
               {"name", "status", "success", "converged", "criterion", "largest_elasticity", "at_bounds", "iterations",
                "evaluations"});
  t.optimizer = r.get_string(opt, "optimizer", "name", "");
  t.status = r.get_string(opt, "optimizer", "status", "");
  t.success = r.get_bool(opt, "optimizer", "success", false);
  t.iterations = static_cast<int>(r.get_uint(opt, "optimizer", "iterations", 0, 0, limits::kMaxIterations));
  t.evaluations = static_cast<int>(r.get_uint(opt, "optimizer", "evaluations", 0, 0, limits::kMaxEvaluations));
  t.search.converged = r.get_bool(opt, "optimizer", "converged", false);
  t.search.criterion = r.get_string(opt, "optimizer", "criterion", "");
  if (const YAML::Node le = opt["largest_elasticity"]; le.IsDefined()) {
    r.expect_map(le, "optimizer.largest_elasticity", {"parameter", "value"});
    t.search.largest_elasticity_parameter = r.get_string(le, "optimizer.largest_elasticity", "parameter", "");
    t.search.largest_elasticity = r.require_double(le, "optimizer.largest_elasticity", "value");
  }
  if (const YAML::Node ab = opt["at_bounds"]; ab.IsDefined()) {
    if (!ab.IsMap()) r.fail(ab, "optimizer.at_bounds", "expected a mapping of parameter names");
    for (const auto& kv : ab) {
      const std::string key = "optimizer.at_bounds." + kv.first.Scalar();
      r.expect_map(kv.second, key, {"bound", "elasticity"});
      const std::string side = r.get_string(kv.second, key, "bound", "");
      if (side != "lower" && side != "upper") r.fail(kv.second["bound"], key + ".bound", "expected lower or upper");
      t.search.at_bounds.push_back(
          {kv.first.Scalar(), side == "upper", r.require_double(kv.second, key, "elasticity")});
    }
  }
  read_search(r, root, t.search);
  const YAML::Node obj = root["objective"];
  r.expect_map(obj, "objective", objective_keys);
  t.training_before = r.require_double(obj, "objective", "training_before");
  t.training_after = r.require_double(obj, "objective", "training_after");
}

}  // namespace

tuning::TunedRecord load_tuned(const std::filesystem::path& file) {
  const YamlReader r(file);
  // yaml-cpp throws on some accesses to a missing key (InvalidNode): reported as a ConfigError.
  return r.guarded([&] {
    const YAML::Node& root = r.root();
    if (root.IsMap() && root["format"].IsDefined() && root["format"].IsScalar() &&
        root["format"].Scalar() == "navtune-tuned-recording/1")
      r.expect_map(
          root, "",
          {"format", "name", "navtune_version", "input_hash", "study", "filter", "recordings", "optimizer", "objective",
           "subject_to", "held_out", "preflight", "values", "starts", "screening", "consistency"});
    else
      r.expect_map(root, "",
                   {"format", "name", "navtune_version", "input_hash", "study", "scenario", "filter", "period", "seeds",
                    "optimizer", "objective", "subject_to", "validation_mse", "validation_per_seed", "values",
                    "period_search", "starts", "screening", "consistency"});
    const bool on_recordings = r.get_string(root, "", "format", "") == "navtune-tuned-recording/1";
    if (r.get_string(root, "", "format", "") != "navtune-tuned/1" && !on_recordings)
      r.fail(root["format"], "format", "expected navtune-tuned/1 or navtune-tuned-recording/1");
    tuning::TunedRecord t;
    t.name = r.get_string(root, "", "name", "");
    t.navtune_version = r.get_string(root, "", "navtune_version", "");
    t.input_hash = r.get_string(root, "", "input_hash", "");
    t.study = r.get_string(root, "", "study", "");
    t.scenario = r.get_string(root, "", "scenario", "");
    t.filter_file = r.get_string(root, "", "filter", "");
    if (t.filter_file.empty()) r.fail(root, "filter", "missing; expected the tuned filter configuration's file");
    if (on_recordings) {
      // A study on recordings: no seeds or period; its held-out scores are for the reader (and the
      // regression tests), the filter and the values are what export-rl needs.
      t.scenario = "recordings";
      read_optimizer_and_objective(r, root, {"kind", "training_before", "training_after"}, t);
      if (const YAML::Node st = root["subject_to"]; st.IsDefined()) t.constraints = read_constraints(r, st);
      const YAML::Node rec = root["recordings"];
      r.expect_map(rec, "recordings", {"mapping", "train", "validate", "split", "reference", "topics"});
      if (const YAML::Node topics = rec["topics"]; topics.IsDefined()) {
        if (!topics.IsMap()) r.fail(topics, "recordings.topics", "expected a mapping of sensor names to topics");
        for (const auto& kv : topics) {
          if (!kv.second.IsScalar() || kv.second.Scalar().empty())
            r.fail(kv.second, "recordings.topics." + kv.first.Scalar(), "expected a topic name");
          t.topics[kv.first.Scalar()] = kv.second.Scalar();
        }
      }
    } else {
      t.period = root["period"].IsDefined() && root["period"].Scalar() != "none"
                     ? r.get_double(root, "", "period", 0.0, Range::positive())
                     : 0.0;
      const YAML::Node seeds = root["seeds"];
      r.expect_map(seeds, "seeds", {"training", "validation"});
      t.training_seeds = r.seed_list(seeds["training"], "seeds.training");
      t.validation_seeds = r.seed_list(seeds["validation"], "seeds.validation");
      read_optimizer_and_objective(r, root, {"training_before", "training_after"}, t);
      if (const YAML::Node st = root["subject_to"]; st.IsDefined()) t.constraints = read_constraints(r, st);
      const YAML::Node v = root["validation_mse"];
      r.expect_map(v, "validation_mse", {"configured", "tuned", "tuned_ci95"});
      t.validation_configured = read_axes(r, v["configured"], "validation_mse.configured");
      t.validation_tuned = read_axes(r, v["tuned"], "validation_mse.tuned");
      t.validation_tuned_ci = read_axes(r, v["tuned_ci95"], "validation_mse.tuned_ci95");
      if (const YAML::Node ps = root["validation_per_seed"]; ps.IsDefined()) {
        r.expect_map(ps, "validation_per_seed", {"x", "y"});
        const char* axes[2] = {"x", "y"};
        for (int k = 0; k < 2; ++k) {
          const std::string key = std::string("validation_per_seed.") + axes[k];
          const YAML::Node list = ps[axes[k]];
          if (!list.IsSequence() || list.size() != t.validation_seeds.size())
            r.fail(list.IsDefined() ? list : ps, key,
                   "expected a list of " + std::to_string(t.validation_seeds.size()) +
                       " MSE values, one per validation seed");
          for (std::size_t i = 0; i < list.size(); ++i)
            t.validation_tuned_per_seed[k].push_back(
                r.as_double(list[i], key + "[" + std::to_string(i) + "]", Range::non_negative()));
        }
      }
    }
    const YAML::Node vals = root["values"];
    if (!vals.IsDefined()) r.fail(root, "values", "missing; expected the tuned value of every free parameter");
    if (!vals.IsMap()) r.fail(vals, "values", "expected a mapping of parameter names (Q.x, R.pose1, ...) to values");
    for (const auto& kv : vals) {
      const std::string name = kv.first.Scalar();
      const std::string key = "values." + name;
      if (!known_parameter(name))
        r.fail(kv.first, key,
               "unknown parameter; expected Q.<state>, P0.<state>, R.<part>, Rvar.<part> (state x ... az, part "
               "pose1, twist0, imu0.orientation, ...) or ukf.alpha, ukf.kappa, ukf.beta");
      // Q and P0 entries are variances (0 switches one off); R scales and R variances must be > 0;
      // the UKF's alpha > 0, kappa and beta any finite number.
      const bool variance = name.rfind("Q.", 0) == 0 || name.rfind("P0.", 0) == 0;
      const Range range = name == "ukf.kappa" || name == "ukf.beta" ? Range::within(-1e6, 1e6)
                          : variance                                ? Range::non_negative()
                                                                    : Range::positive();
      t.values[name] = r.as_double(kv.second, key, range);
    }
    if (t.values.empty()) r.fail(vals, "values", "no values; expected the tuned value of every free parameter");
    t.consistency = read_consistency(r, root);
    if (const YAML::Node ps = root["period_search"]; ps.IsDefined()) {
      r.expect_map(ps, "period_search", {"method", "target_horizontal_mse", "candidates"});
      t.period_method = r.get_string(ps, "period_search", "method", "");
      t.target_horizontal_mse = r.require_double(ps, "period_search", "target_horizontal_mse", Range::positive());
      const YAML::Node c = ps["candidates"];
      for (std::size_t i = 0; c.IsSequence() && i < c.size(); ++i) {
        const std::string key = "period_search.candidates[" + std::to_string(i) + "]";
        r.expect_map(c[i], key, {"period", "horizontal_upper", "feasible"});
        t.candidates.push_back({r.require_double(c[i], key, "period"), r.require_double(c[i], key, "horizontal_upper"),
                                r.get_bool(c[i], key, "feasible", false)});
      }
    }
    return t;
  });
}

void check_tuned_against_filter(const std::filesystem::path& file, const tuning::TunedRecord& record,
                                const filter::FilterConfig& filter, const std::filesystem::path& filter_file) {
  const YamlReader r(file);
  // yaml-cpp throws on some accesses to a missing key (InvalidNode): reported as a ConfigError.
  return r.guarded([&] {
    const YAML::Node values = r.root()["values"];
    for (const auto& entry : record.values) {
      const std::string& name = entry.first;  // not structured bindings: clang 14 cannot capture them
      const double value = entry.second;
      const std::string key = "values." + name;
      const YAML::Node at = values[name];
      const auto state_of = [&](const char* prefix) {
        return static_cast<int>(std::find(kStateNames.begin(), kStateNames.end(), name.substr(std::strlen(prefix))) -
                                kStateNames.begin());
      };
      const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); };
      if (name.rfind("Q.", 0) == 0 || name.rfind("P0.", 0) == 0) {
        const bool q = name[0] == 'Q';
        const int k = state_of(q ? "Q." : "P0.");
        const double in_filter =
            q ? filter.base.process_noise_covariance(k, k) : filter.base.initial_estimate_covariance(k, k);
        if (!same(value, in_filter))
          r.fail(at, key,
                 shortest(value) + ", but " + filter_file.string() + " has " + shortest(in_filter) + " in its " +
                     (q ? "process_noise_covariance" : "initial_estimate_covariance") +
                     ": the two files disagree (edited by hand?)");
      } else if (name.rfind("ukf.", 0) == 0) {
        const std::size_t j = static_cast<std::size_t>(
            std::find_if(tuning::kSigmaPointParameters.begin(), tuning::kSigmaPointParameters.end(),
                         [&](const char* p) { return name == "ukf." + std::string(p); }) -
            tuning::kSigmaPointParameters.begin());
        const double in_filter = j == 0 ? filter.ukf.alpha : j == 1 ? filter.ukf.kappa : filter.ukf.beta;
        if (filter.type != filter::FilterType::Ukf || !same(value, in_filter))
          r.fail(at, key,
                 shortest(value) + ", but " + filter_file.string() +
                     (filter.type != filter::FilterType::Ukf ? " configures the EKF" : " has " + shortest(in_filter)) +
                     ": the two files disagree (edited by hand?)");
      } else {
        const std::string part = name.substr(name.find('.') + 1);
        const std::string input = part.substr(0, part.find('.'));
        if (std::none_of(filter.inputs.begin(), filter.inputs.end(),
                         [&](const filter::InputConfig& in) { return in.parameter == input; }))
          r.fail(at, key, "the filter " + filter_file.string() + " has no input " + input);
      }
    }
  });
}

}  // namespace navtune::config
