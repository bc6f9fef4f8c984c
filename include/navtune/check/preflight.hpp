#pragma once
// Pre-flight checks of a measurement log against the filter that will fuse it, before tuning on
// it: the conventions robot_localization assumes (REP-103/145: an accelerometer at rest reads +g
// on base_link's up axis, SI units, angles in radians), the covariances and stamps of every input,
// and the innovation means of a short replay of the filter as given. Each finding names the input,
// gives the evidence in numbers and the fix in words (docs/recordings.md, "Pre-flight checks").
//
// Everything about frames and what the filter fuses comes from the node's own front end
// (filter::prepare_measurements: the static transforms, gravity removal, masks) and the one
// replay; nothing here re-implements them.
#include "navtune/filter/filter_config.hpp"
#include "navtune/log/measurement_log.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace navtune::check {

/// fail: the filter would fuse something wrong (tuning on it would fit Q to the error), so
/// `navtune tune` refuses the recording; warn: suspicious or unusual, worth a look; pass.
enum class Severity { Pass, Warn, Fail };

std::string_view to_string(Severity severity);

struct Finding {
  std::string check;      // accelerometer, gyro, orientation, depth, covariance, stamps, innovation
  std::string input;      // the log sensor ("imu")
  std::string parameter;  // the filter input reading it ("imu0"); "" when the filter does not read it
  Severity severity = Severity::Pass;
  std::string evidence;  // what was measured, with numbers
  std::string fix;       // what to change, in words ("" for a pass)
};

struct Options {
  /// The still window's length (s): at least this long, low gyro rate and accelerometer scatter.
  double still_seconds = 1.0;
  /// The untuned replay for the innovation means covers the log's first this many seconds.
  double replay_seconds = 60.0;
};

struct Report {
  std::vector<Finding> findings;  // in input order, each input's checks in a fixed order

  bool failed() const;
  std::vector<Finding> failures() const;
};

/// Runs every check on the log's sensors that the filter reads. Throws InvalidArgument for
/// options out of range (still_seconds in (0, 3600], replay_seconds in (0, 1e6]) and, as
/// filter::prepare_measurements does, for a filter that does not fit the log (a missing sensor,
/// a frame without a transform). A filter that diverges in the short replay is a finding, not an
/// error.
Report check_log(const filter::FilterConfig& config, const log::MeasurementLog& log, const Options& options = {});

}  // namespace navtune::check
