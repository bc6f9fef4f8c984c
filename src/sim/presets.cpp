#include "navtune/core/error.hpp"
#include "navtune/sim/scenario_spec.hpp"

namespace navtune::sim {

// The paper's Table I lists the uuv_simulator values but no IMU amplitude; uuv_simulator's
// default amplitude is 0, which switches the listed IMU noise off entirely ("as-run"). The
// "as-intended" preset applies every listed noise.
void apply_preset(ScenarioSpec& spec, const std::string& preset) {
  const bool as_run = preset == "as-run";
  if (!as_run && preset != "as-intended")
    throw InvalidArgument("unknown preset '" + preset + "' (expected as-intended or as-run)");
  spec.preset = preset;
  if (spec.imu) {
    spec.imu->noise_amplitude = as_run ? 0.0 : 1.0;
    spec.imu->orientation_noise_uuv_quirk = as_run;
  }
  if (spec.dvl) {
    spec.dvl->noise_sigma = 0.05;
    spec.dvl->noise_amplitude = 2.0;
  }
  if (spec.depth) {
    spec.depth->noise_sigma = 3.0;
    spec.depth->noise_amplitude = as_run ? 0.0 : 1.0;
  }
}

}  // namespace navtune::sim
