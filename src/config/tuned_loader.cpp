#include "navtune/config/tuned_loader.hpp"

#include "navtune/core/limits.hpp"
#include "yaml_reader.hpp"

namespace navtune::config {
namespace {

std::array<double, 6> read_axes(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  r.expect_map(n, key, {"x", "y", "z", "roll", "pitch", "yaw"});
  std::array<double, 6> v{};
  const char* axes[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int k = 0; k < 6; ++k) v[k] = r.require_double(n, key, axes[k]);
  return v;
}

}  // namespace

tuning::TunedRecord load_tuned(const std::filesystem::path& file) {
  const YamlReader r(file);
  const YAML::Node& root = r.root();
  r.expect_map(root, "",
               {"format", "name", "navtune_version", "input_hash", "study", "scenario", "filter", "period", "seeds",
                "optimizer", "objective", "validation_mse", "validation_per_seed", "values", "period_search"});
  if (r.get_string(root, "", "format", "") != "navtune-tuned/1")
    r.fail(root["format"], "format", "expected navtune-tuned/1");
  tuning::TunedRecord t;
  t.name = r.get_string(root, "", "name", "");
  t.navtune_version = r.get_string(root, "", "navtune_version", "");
  t.input_hash = r.get_string(root, "", "input_hash", "");
  t.study = r.get_string(root, "", "study", "");
  t.scenario = r.get_string(root, "", "scenario", "");
  t.filter_file = r.get_string(root, "", "filter", "");
  if (t.filter_file.empty()) r.fail(root, "filter", "missing; expected the tuned filter configuration's file");
  t.period = root["period"].IsDefined() && root["period"].Scalar() != "none"
                 ? r.get_double(root, "", "period", 0.0, Range::positive())
                 : 0.0;
  const YAML::Node seeds = root["seeds"];
  r.expect_map(seeds, "seeds", {"training", "validation"});
  t.training_seeds = r.seed_list(seeds["training"], "seeds.training");
  t.validation_seeds = r.seed_list(seeds["validation"], "seeds.validation");
  const YAML::Node opt = root["optimizer"];
  r.expect_map(opt, "optimizer", {"name", "status", "success", "iterations", "evaluations"});
  t.optimizer = r.get_string(opt, "optimizer", "name", "");
  t.status = r.get_string(opt, "optimizer", "status", "");
  t.success = r.get_bool(opt, "optimizer", "success", false);
  t.iterations = static_cast<int>(r.get_uint(opt, "optimizer", "iterations", 0, 0, limits::kMaxIterations));
  t.evaluations = static_cast<int>(r.get_uint(opt, "optimizer", "evaluations", 0, 0, limits::kMaxEvaluations));
  const YAML::Node obj = root["objective"];
  r.expect_map(obj, "objective", {"training_before", "training_after"});
  t.training_before = r.require_double(obj, "objective", "training_before");
  t.training_after = r.require_double(obj, "objective", "training_after");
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
        r.fail(
            list.IsDefined() ? list : ps, key,
            "expected a list of " + std::to_string(t.validation_seeds.size()) + " MSE values, one per validation seed");
      for (std::size_t i = 0; i < list.size(); ++i)
        t.validation_tuned_per_seed[k].push_back(
            r.as_double(list[i], key + "[" + std::to_string(i) + "]", Range::non_negative()));
    }
  }
  if (const YAML::Node vals = root["values"]; vals.IsMap())
    for (const auto& kv : vals) t.values[kv.first.Scalar()] = r.as_double(kv.second, "values." + kv.first.Scalar());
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
}

}  // namespace navtune::config
