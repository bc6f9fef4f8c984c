#include "navtune/config/study_loader.hpp"

#include "filter_fields.hpp"
#include "navtune/config/experiment_loader.hpp"
#include "navtune/config/filter_loader.hpp"
#include "navtune/config/import_mapping_loader.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/config/tuned_loader.hpp"
#include "navtune/core/limits.hpp"
#include "navtune/optim/optimizer.hpp"
#include "navtune/recording/import.hpp"
#include "navtune/tuning/recording_study.hpp"
#include "study_fields.hpp"
#include "yaml_reader.hpp"

#include <algorithm>

namespace navtune::config {
namespace {

std::vector<std::string> path_list(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() == 0) r.fail(n, key, "expected a list of recording paths");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar() || n[i].Scalar().empty())
      r.fail(n[i], key + "[" + std::to_string(i) + "]", "expected a recording path");
    out.push_back(n[i].Scalar());
  }
  return out;
}

// A study on recordings: `recordings: {mapping, train, validate | split, reference}` instead of
// a scenario and seeds (tuning/recording_study.hpp). The recordings are imported here, in memory.
void read_recordings(const YamlReader& r, const YAML::Node& root, tuning::StudySpec& s) {
  const YAML::Node rec = root["recordings"];
  for (const char* key :
       {"scenario", "preset", "resurfacing_period", "training_seeds", "validation_seeds", "period_search"})
    if (root[key].IsDefined())
      r.fail(root[key], key,
             "a study on recordings has no " + std::string(key) +
                 ": its data are the recordings (train, and validate or split)");
  r.expect_map(rec, "recordings", {"mapping", "train", "validate", "split", "reference"});
  const std::filesystem::path base = s.file.parent_path();
  tuning::RecordingData d;
  d.mapping = r.get_string(rec, "recordings", "mapping", "");
  if (d.mapping.empty())
    r.fail(rec, "recordings.mapping", "missing; expected an import mapping (configs/recordings/*.yaml)");
  if (!rec["train"].IsDefined()) r.fail(rec, "recordings.train", "missing; expected a list of recording paths");
  const std::vector<std::string> train = path_list(r, rec["train"], "recordings.train");
  std::vector<std::string> validate;
  if (rec["validate"].IsDefined()) validate = path_list(r, rec["validate"], "recordings.validate");
  if (const YAML::Node sp = rec["split"]; sp.IsDefined()) {
    r.expect_map(sp, "recordings.split", {"train_until"});
    if (!validate.empty())
      r.fail(sp, "recordings.split", "give either validate recordings or a time split of one training recording");
    if (train.size() != 1)
      r.fail(sp, "recordings.split",
             "a time split needs exactly one training recording, found " + std::to_string(train.size()));
    d.train_until = r.require_double(sp, "recordings.split", "train_until", Range{0.0, 1.0, true, true});
  } else if (validate.empty()) {
    r.fail(rec, "recordings.validate",
           "missing; held-out data are needed: validate recordings, or split: {train_until: fraction}");
  }
  for (const auto& v : validate)
    if (std::find(train.begin(), train.end(), v) != train.end())
      r.fail(rec["validate"], "recordings.validate",
             "'" + v + "' is also a training recording; held-out data must differ");
  const bool nll = s.objective.kind == tuning::ObjectiveOptions::Kind::InnovationNll;
  if (const YAML::Node ref = rec["reference"]; ref.IsDefined()) {
    r.expect_map(ref, "recordings.reference", {"sensor"});
    d.reference = r.get_string(ref, "recordings.reference", "sensor", "");
    if (d.reference.empty()) r.fail(ref, "recordings.reference.sensor", "missing; expected the mapping's sensor name");
    if (d.train_until == 0.0)
      r.fail(ref, "recordings.reference",
             "the reference is aligned to the filter's frame on the training part of the same recording: give "
             "split: {train_until: fraction} instead of validate recordings");
    for (const auto& in : s.filter.inputs)
      if (in.sensor == d.reference)
        r.fail(ref["sensor"], "recordings.reference.sensor",
               "the filter fuses '" + d.reference + "' (" + in.parameter + "), so it is no held-out reference");
    if (nll) r.fail(root["objective"], "objective.kind", "a reference is scored by mse; innovation_nll needs none");
    for (int k = 2; k < 6; ++k)
      if (s.objective.axis_weights[static_cast<std::size_t>(k)] != 0.0)
        r.fail(root["objective"], "objective.weights", "the reference gives horizontal positions: weight x and y only");
    if (optim::uses_gradient(s.optimizer.optimizer))
      r.fail(root["optimizer"].IsDefined() ? root["optimizer"] : root, "optimizer.name",
             "the reference objective (after its alignment) has no exact gradient: use a derivative-free "
             "optimiser (nlopt:LN_BOBYQA, nlopt:LN_SBPLX, ...)");
  } else if (!nll) {
    r.fail(root["objective"].IsDefined() ? root["objective"] : root, "objective.kind",
           "a recording has no truth: use innovation_nll, or mse against recordings.reference");
  }
  if (s.objective.nees_weight > 0.0)
    r.fail(root["objective"], "objective.nees_weight", "a recording has no truth to compute the NEES with");
  for (const tuning::Measure& m : s.objective.measures) {
    if (tuning::nees_dof(m) > 0)
      r.fail(root["objective"]["subject_to"], "objective.subject_to.nees",
             "a recording has no truth to compute the NEES with; hold each input's NIS instead (nis: [parts] or all)");
    if (!d.reference.empty())
      r.fail(root["objective"]["subject_to"], "objective.subject_to.nis",
             "NIS constraints go with the innovation likelihood (objective.kind: innovation_nll), whose replay "
             "computes them with their gradients; the reference objective has neither");
  }
  for (const tuning::FreeGroup& g : s.free)
    if (g.kind == tuning::FreeGroup::Kind::MeasurementScale || g.kind == tuning::FreeGroup::Kind::MeasurementVariance)
      r.fail(root["free"], "free",
             "robot_localization takes R from each message's covariance, so a tuned R cannot be written to its "
             "parameter file: free process_noise (and initial_covariance)");
  const std::filesystem::path mapping_file = base / d.mapping;
  const recording::ImportMapping mapping = load_import_mapping(mapping_file);
  s.inputs.push_back(mapping_file);
  for (const auto& m : mapping.sensors) d.topics[m.name] = m.topic;
  if (!d.reference.empty() && std::none_of(mapping.sensors.begin(), mapping.sensors.end(),
                                           [&](const auto& m) { return m.name == d.reference; }))
    r.fail(rec["reference"]["sensor"], "recordings.reference.sensor",
           "the mapping " + d.mapping + " has no sensor '" + d.reference + "'");
  auto import = [&](const std::string& name) {
    s.inputs.push_back(base / name);
    return tuning::RecordingLog{name, recording::import_recording(base / name, mapping).log};
  };
  for (const auto& t : train) d.train.push_back(import(t));
  for (const auto& v : validate) d.validate.push_back(import(v));
  for (const tuning::RecordingWindow& w : tuning::recording_windows(d, s.filter)) {
    const auto problem = tuning::window_shortfall(w, d);
    if (!problem) continue;
    const YAML::Node at = d.train_until > 0.0 ? rec["split"]["train_until"]
                                              : rec[w.validation_recording ? "validate" : "train"][w.recording];
    r.fail(at, tuning::window_key(w, d), *problem);
  }
  s.recordings = std::move(d);
}

// How the study searches, when given: objective, optimizer, gradient, screening and starts.
void read_search_keys(const YamlReader& r, const YAML::Node& root, tuning::StudySpec& s) {
  if (const YAML::Node o = root["objective"]; o.IsDefined()) read_objective(r, o, s.objective);
  if (const YAML::Node o = root["optimizer"]; o.IsDefined()) read_optimizer(r, o, s.optimizer);
  if (!s.objective.measures.empty() && !optim::handles_constraints(s.optimizer.optimizer))
    r.fail(root["optimizer"], "optimizer.name",
           "objective.subject_to needs an optimiser that takes constraints (ipopt, nlopt:LD_MMA, nlopt:LD_SLSQP, "
           "nlopt:LN_COBYLA, nlopt:GN_ISRES), found '" +
               s.optimizer.optimizer + "'");
  if (const YAML::Node o = root["gradient"]; o.IsDefined()) {
    read_gradient(r, o, s.gradient);
    s.gradient_given = true;
  }
  if (const YAML::Node n = root["screening"]; n.IsDefined()) read_screening(r, n, s.screening);
  if (const YAML::Node n = root["starts"]; n.IsDefined()) read_starts(r, n, s.starts);
}

}  // namespace

tuning::StudySpec load_study(const std::filesystem::path& file) {
  const YamlReader r(file);
  // yaml-cpp throws on some accesses to a missing key (InvalidNode): reported as a ConfigError.
  return r.guarded([&] {
    const YAML::Node& root = r.root();
    r.expect_map(root, "",
                 {"name", "scenario", "preset", "resurfacing_period", "filter", "node", "free", "objective",
                  "optimizer", "gradient", "training_seeds", "validation_seeds", "period_search", "start_from",
                  "start_values", "recordings", "screening", "starts"});
    tuning::StudySpec s;
    s.file = file;
    s.inputs.push_back(file);
    s.name = r.get_string(root, "", "name", file.stem().string());
    const std::filesystem::path base = file.parent_path();
    const std::string scenario = r.get_string(root, "", "scenario", "");
    const std::string filter = r.get_string(root, "", "filter", "");
    const bool on_recordings = root["recordings"].IsDefined();
    if (scenario.empty() && !on_recordings)
      r.fail(root, "scenario", "missing; expected a scenario YAML path (or recordings)");
    if (filter.empty()) r.fail(root, "filter", "missing; expected a filter YAML path");
    if (on_recordings) {
      s.filter = load_filter(base / filter);
      s.filter.type = read_node_type(r, root, "", s.filter.type);
      s.inputs.push_back(base / filter);
      s.free = read_free_groups(r, root);
      read_search_keys(r, root, s);
      if (root["start_from"].IsDefined() || root["start_values"].IsDefined())
        r.fail(root["start_from"].IsDefined() ? root["start_from"] : root["start_values"], "start_values",
               "not supported for a study on recordings");
      read_recordings(r, root, s);
      return s;
    }
    s.scenario = load_scenario(base / scenario);
    s.filter = load_filter(base / filter);
    // The same configuration in the other robot_localization node (ekf_ or ukf_localization_node).
    s.filter.type = read_node_type(r, root, "", s.filter.type);
    s.inputs.push_back(base / scenario);
    s.inputs.push_back(base / filter);
    const std::string preset = r.get_string(root, "", "preset", "");
    if (!preset.empty() && preset != "as-intended" && preset != "as-run")
      r.fail(root["preset"], "preset", "expected as-intended or as-run, found '" + preset + "'");
    override_scenario(s.scenario, preset,
                      r.get_double(root, "", "resurfacing_period", 0.0, Range::positive_up_to(limits::kMaxDuration)));

    s.free = read_free_groups(r, root);
    for (const tuning::FreeGroup& g : s.free) {
      if (g.kind == tuning::FreeGroup::Kind::SigmaPoints && s.filter.type != filter::FilterType::Ukf)
        r.fail(root["free"]["ukf"], "free.ukf",
               "alpha, kappa and beta are the UKF's; this study's filter is the EKF (set node: ukf_localization_node)");
    }
    const auto mark_of = [&](const YAML::Node& n) {
      return tuning::StudySpec::Mark{r.file(), n.Mark().line + 1, n.Mark().column + 1};
    };
    if (const YAML::Node from_node = root["start_from"]; from_node.IsDefined()) {
      const std::filesystem::path from = base / r.get_string(root, "", "start_from", "");
      s.start_values = load_tuned(from).values;
      for (const auto& kv : s.start_values) s.start_value_marks[kv.first] = mark_of(from_node);
      s.inputs.push_back(from);
    }
    if (const YAML::Node v = root["start_values"]; v.IsDefined()) {
      if (!v.IsMap()) r.fail(v, "start_values", "expected a mapping of parameter names (Q.x, R.pose1, ...) to values");
      for (const auto& kv : v) {
        const std::string name = kv.first.Scalar();
        s.start_values[name] = r.as_double(kv.second, "start_values." + name, Range::positive());
        s.start_value_marks[name] = mark_of(kv.first);
      }
    }

    read_search_keys(r, root, s);
    for (const tuning::Measure& m : s.objective.measures)
      if (tuning::nees_dof(m) == 0)
        r.fail(root["objective"]["subject_to"], "objective.subject_to.nis",
               "NIS constraints are for studies on recordings; a simulated study has truth: hold the NEES "
               "instead (nees: [horizontal, pose])");
    read_seed_lists(r, root, s.training_seeds, s.validation_seeds);
    // Tuning simulates every training seed and keeps their logs while it prepares them.
    check_run_fits(r, s.scenario, root["scenario"], "scenario", root["resurfacing_period"], "resurfacing_period",
                   base / filter, s.filter, s.training_seeds.size(), root["training_seeds"], "training_seeds");
    if (const YAML::Node p = root["period_search"]; p.IsDefined()) {
      r.expect_map(
          p, "period_search",
          {"target_horizontal_mse", "bounds", "tolerance", "method", "max_candidates", "candidates", "step", "refine"});
      if (s.scenario.resurfacing.mode == sim::ResurfacingMode::None)
        r.fail(p, "period_search",
               "the scenario has no resurfacing (resurfacing.mode none): there is no period to search");
      s.period.mode = tuning::PeriodSearch::Mode::LongestFeasible;
      s.period.target_horizontal_mse = r.require_double(p, "period_search", "target_horizontal_mse", Range::positive());
      read_period_method(r, p, s.period);
    }
    return s;
  });
}

}  // namespace navtune::config
