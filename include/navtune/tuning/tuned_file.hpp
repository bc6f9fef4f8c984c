#pragma once
// tuned.yaml: what a study found (values, objective on training and validation seeds, optimiser
// status, iterations, evaluations, seeds, navtune version, a hash of the inputs), beside the
// tuned filter configuration (filter.yaml) it describes.
#include "navtune/tuning/tuner.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace navtune::tuning {

/// How the optimisation ended: screening, every start, the chosen one (both tuned formats).
struct SearchRecord {
  bool converged = false;  // a first-order criterion holds at the chosen start's optimum
  std::string criterion;   // which ("" when it did not converge)
  // At the tuned point: the largest |elasticity| of a parameter free to move, and which ("" none).
  double largest_elasticity = 0.0;
  std::string largest_elasticity_parameter;
  // The parameters a bound holds at the tuned point (the gradient points out of the box there).
  struct AtBound {
    std::string name;
    bool upper = false;
    double elasticity = 0.0;
  };
  std::vector<AtBound> at_bounds;
  double elasticity_below = 0.0;             // the screening threshold; 0: screening off
  std::string screening_note;                // why screening did not apply ("" when it did or was off)
  std::vector<ScreenedParameter> screening;  // every free parameter when screening applied
  struct Start {
    std::string origin, status;
    bool converged = false;
    std::string criterion;
    int iterations = 0, evaluations = 0;
    double value = 0.0;  // training objective at its end
  };
  std::vector<Start> starts;
  int chosen_start = 0;
};

/// `parameters`: the free parameters in the optimiser's order (names for the elasticities).
SearchRecord make_search_record(const SearchOutcome& outcome, const Screening& screening,
                                const std::vector<FreeParameter>& parameters);

struct TunedRecord {
  std::string name;
  std::string navtune_version;
  std::string input_hash;
  std::string study;        // the study file as given
  std::string filter_file;  // the tuned filter configuration, relative to tuned.yaml
  double period = 0.0;      // 0: no resurfacing
  std::vector<std::uint64_t> training_seeds, validation_seeds;
  std::string optimizer, status;
  bool success = false;
  int iterations = 0, evaluations = 0;  // summed over every start
  SearchRecord search;                  // empty in records written before navtune recorded it
  double training_before = 0.0, training_after = 0.0;
  std::array<double, 6> validation_configured{}, validation_tuned{};  // mean MSE per axis
  std::array<double, 6> validation_tuned_ci{};
  // The tuned filter's mse_x and mse_y on each validation seed, in seed order, so that two
  // studies on the same scenario and seeds can be compared seed by seed (paired). Empty in
  // records written before navtune recorded them.
  std::array<std::vector<double>, 2> validation_tuned_per_seed;
  std::string scenario;  // the scenario's name and preset, e.g. "paper (as-run)"; empty in older records
  std::map<std::string, double> values;  // free parameter -> tuned value
  struct Candidate {
    double period;
    double horizontal_upper;  // upper 95 % bound of mse_x + mse_y on the validation seeds
    bool feasible;
  };
  std::string period_method;  // empty when the period was not searched
  double target_horizontal_mse = 0.0;
  std::vector<Candidate> candidates;  // every period tuned, in search order
  // objective.subject_to: each measure's band and its training value at the tuned point.
  struct Constraint {
    std::string measure;  // "nees_horizontal", "nees_pose"
    eval::Band band;
    double training = 0.0;
    bool satisfied = false;
  };
  std::vector<Constraint> constraints;
  // A study on recordings: each log sensor's topic, which export-rl writes in place of the sensor name.
  std::map<std::string, std::string> topics;
  // The tuned filter's consistency tests on the validation seeds (or held-out recordings: the
  // innovation tests only), pooled; absent in records written before navtune recorded them.
  std::optional<eval::Consistency> consistency;
};

/// The record of the chosen candidate of a study. Throws InvalidArgument when no candidate met
/// the target (there is nothing to record).
TunedRecord make_record(const StudySpec& spec, const StudyResult& result, const std::string& study_path,
                        const std::string& filter_file);

// The YAML text is written by config::tuned_to_yaml (config owns every YAML reader and writer).

}  // namespace navtune::tuning
