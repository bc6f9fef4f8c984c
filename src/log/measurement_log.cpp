#include "navtune/log/measurement_log.hpp"

#include "csv.hpp"
#include "manifest.hpp"
#include "navtune/core/error.hpp"
#include "navtune/core/limits.hpp"
#include "navtune/core/state.hpp"
#include "navtune/core/version.hpp"
#include "navtune/log/table_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <system_error>

namespace navtune::log {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string>& truth_columns() {
  static const std::vector<std::string> columns(kStateNames.begin(), kStateNames.end());
  return columns;
}

std::string effective_file(const SensorInfo& info) { return info.file.empty() ? info.name + ".csv" : info.file; }

// ---------------------------------------------------------------------------------------------
// Validation before writing: anything read_log() would reject is refused up front, so a
// simulator bug shows up where it happens rather than when the log is read back.

[[noreturn]] void invalid(const std::string& problem) { throw InvalidArgument("write_log: " + problem); }

void check_finite(double value, const std::string& what) {
  if (!std::isfinite(value)) invalid(what + " is not finite (" + detail::format_number(value) + ")");
}

void check_table(const Table& table, const std::vector<std::string>& expected, const std::string& what) {
  if (table.columns != expected) {
    std::string names;
    for (const auto& column : expected) names += (names.empty() ? "" : ",") + column;
    invalid(what + ": table columns must be " + names);
  }
  if (table.data.size() != table.rows() * table.cols()) {
    invalid(what + ": table has " + std::to_string(table.data.size()) + " values for " + std::to_string(table.rows()) +
            " rows of " + std::to_string(table.cols()) + " columns");
  }
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (!std::isfinite(table.t[r]) || (r > 0 && table.t[r] < table.t[r - 1])) {
      invalid(what + ": row " + std::to_string(r) + ": time " + detail::format_number(table.t[r]) +
              " is not finite or goes backwards");
    }
    const double* values = table.row(r);
    for (std::size_t c = 0; c < table.cols(); ++c) {
      if (!std::isfinite(values[c])) {
        invalid(what + ": row " + std::to_string(r) + ", column '" + table.columns[c] + "' is not finite (" +
                detail::format_number(values[c]) + ")");
      }
    }
  }
}

// Event strings go into CSV unquoted, and the reader trims blanks.
void check_csv_text(const std::string& text, const std::string& what) {
  const bool bad_char = text.find_first_of(",\"\n\r") != std::string::npos;
  if (text.empty() || bad_char || detail::trim_blanks(text).size() != text.size()) {
    invalid(what + " '" + text + "' must be non-empty, without commas, quotes, line breaks or " + "surrounding blanks");
  }
}

bool same_info(const SensorInfo& a, const SensorInfo& b) {
  return a.name == b.name && a.kind == b.kind && effective_file(a) == effective_file(b) && a.rate_hz == b.rate_hz &&
         a.frame == b.frame && a.child_frame == b.child_frame && a.per_sample_covariance == b.per_sample_covariance &&
         a.receive_times == b.receive_times && a.noise_std == b.noise_std && a.reported_std == b.reported_std &&
         a.parameters == b.parameters;
}

void check_sensor(const SensorSeries& sensor, std::set<std::string>& names, std::set<std::string>& files) {
  const SensorInfo& info = sensor.info;
  const std::string what = "sensor '" + info.name + "'";
  if (info.name.empty()) invalid("a sensor has an empty name");
  if (!names.insert(info.name).second) invalid("duplicate sensor name '" + info.name + "'");
  const std::string file = effective_file(info);
  if (!detail::is_safe_relative_file(file)) {
    invalid(what + ": file '" + file + "' must be a relative path inside the log directory");
  }
  if (!files.insert(fs::path(file).lexically_normal().string()).second) {
    invalid(what + ": file '" + file + "' is already used by another file of the log");
  }
  check_finite(info.rate_hz, what + " rate");
  if (info.rate_hz < 0.0) invalid(what + ": rate must not be negative (0 means unknown)");
  const std::size_t cols = columns_for(info.kind).size();
  for (auto [key, values] : {std::pair{"noise_std", &info.noise_std}, std::pair{"reported_std", &info.reported_std}}) {
    if (!values->empty() && values->size() != cols) {
      invalid(what + ": " + key + " has " + std::to_string(values->size()) + " values, kind '" +
              std::string(to_string(info.kind)) + "' has " + std::to_string(cols) + " columns");
    }
    for (double value : *values) {
      check_finite(value, what + " " + key);
      if (value < 0.0) invalid(what + ": " + key + " values must not be negative");
    }
  }
  for (const auto& [key, value] : info.parameters) {
    if (key.empty()) invalid(what + ": a parameter has an empty name");
    check_finite(value, what + " parameter '" + key + "'");
  }
  check_table(sensor.table, table_columns(info), what);
  if (info.receive_times) {
    const std::size_t c = sensor.table.cols() - 1;
    for (std::size_t r = 1; r < sensor.table.rows(); ++r) {
      if (sensor.table.at(r, c) < sensor.table.at(r - 1, c))
        invalid(what + ": row " + std::to_string(r) + ": t_receive " + detail::format_number(sensor.table.at(r, c)) +
                " goes backwards");
    }
  }
}

void check_transform(const FrameTransform& transform, std::size_t index) {
  const std::string what = "transform " + std::to_string(index + 1);
  if (transform.parent.empty() || transform.child.empty()) invalid(what + ": parent and child frames must be named");
  if (transform.parent == transform.child) invalid(what + ": parent and child are the same frame");
  double norm2 = 0.0;
  for (double v : transform.translation) check_finite(v, what + " translation");
  for (double v : transform.rotation) {
    check_finite(v, what + " rotation");
    norm2 += v * v;
  }
  if (std::fabs(std::sqrt(norm2) - 1.0) > 1e-6) invalid(what + ": the rotation quaternion is not of unit length");
}

void check_for_write(const MeasurementLog& log) {
  const Manifest& manifest = log.manifest;
  if (manifest.format != kLogFormat) {
    invalid("format '" + manifest.format + "' is not " + std::string(kLogFormat));
  }
  check_finite(manifest.duration, "duration");
  if (manifest.duration < 0.0) invalid("duration must not be negative");
  for (const auto& [key, value] : manifest.mission) {
    if (key.empty()) invalid("a mission entry has an empty name");
  }
  // The log carries sensor descriptions twice (manifest.sensors and sensors[i].info); the
  // series are written, so a manifest copy that disagrees with them is a caller bug.
  if (!manifest.sensors.empty()) {
    if (manifest.sensors.size() != log.sensors.size()) {
      invalid("manifest lists " + std::to_string(manifest.sensors.size()) + " sensors but the log has " +
              std::to_string(log.sensors.size()) + " series");
    }
    for (std::size_t i = 0; i < log.sensors.size(); ++i) {
      if (!same_info(manifest.sensors[i], log.sensors[i].info)) {
        invalid("manifest.sensors[" + std::to_string(i) + "] ('" + manifest.sensors[i].name +
                "') differs from sensors[" + std::to_string(i) + "].info");
      }
    }
  }
  // Reserve the fixed names even without truth: the reader would take a sensor's truth.csv
  // for ground truth.
  std::set<std::string> files = {std::string(kManifestFile), std::string(kTruthFile), std::string(kEventsFile)};
  std::set<std::string> names;
  for (const auto& sensor : log.sensors) check_sensor(sensor, names, files);
  for (std::size_t i = 0; i < manifest.transforms.size(); ++i) check_transform(manifest.transforms[i], i);
  if (const auto conflict = first_frame_tree_conflict(manifest.transforms)) {
    const FrameTransform& t = manifest.transforms[conflict->index];
    invalid("transform " + std::to_string(conflict->index + 1) + " (" + t.parent + " <- " + t.child + ") " +
            (conflict->fault == FrameTreeFault::loop ? "closes a loop of frames"
                                                     : "gives frame '" + t.child + "' a second parent"));
  }
  if (log.truth) check_table(*log.truth, truth_columns(), "truth");
  for (std::size_t i = 0; i < log.events.size(); ++i) {
    const TruthEvent& event = log.events[i];
    const std::string what = "event " + std::to_string(i);
    check_csv_text(event.kind, what + " kind");
    check_csv_text(event.sensor, what + " sensor");
    check_finite(event.t_start, what + " t_start");
    check_finite(event.t_end, what + " t_end");
    if (event.t_end < event.t_start) invalid(what + ": t_end is before t_start");
  }
}

// ---------------------------------------------------------------------------------------------
// Atomic directory writing

[[noreturn]] void io_failure(const fs::path& dir, const std::string& reason) {
  throw IoError("cannot write measurement log '" + dir.string() + "': " + reason);
}

/// Removes the temporary directory unless the write was committed.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(fs::path path) : path_(std::move(path)) {}
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  ~TemporaryDirectory() {
    if (armed_) {
      std::error_code ignored;
      fs::remove_all(path_, ignored);
    }
  }
  const fs::path& path() const { return path_; }
  void release() { armed_ = false; }

 private:
  fs::path path_;
  bool armed_ = true;
};

/// `<parent>/<name>.partial-<pid>-<n>`: unique across processes (pid) and threads (n).
fs::path sibling_name(const fs::path& target, const std::string& suffix) { return partial_sibling(target, suffix); }

fs::path make_temporary_directory(const fs::path& target) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path candidate = sibling_name(target, "");
    std::error_code error;
    if (fs::create_directory(candidate, error)) return candidate;
    if (error) io_failure(target, "cannot create '" + candidate.string() + "': " + error.message());
  }
  io_failure(target, "cannot find a free temporary directory name next to it");
}

void write_file_in(const fs::path& root, const std::string& relative, std::string_view content) {
  const fs::path path = root / relative;
  if (path.has_parent_path() && path.parent_path() != root) {
    fs::create_directories(path.parent_path());
  }
  detail::write_text_file(path, content);
}

void write_contents(const MeasurementLog& log, const fs::path& root) {
  for (const auto& sensor : log.sensors) {
    write_file_in(root, effective_file(sensor.info), detail::format_table_csv(sensor.table));
  }
  std::optional<std::string> truth_file;
  std::optional<std::string> events_file;
  if (log.truth) {
    truth_file = std::string(kTruthFile);
    write_file_in(root, *truth_file, detail::format_table_csv(*log.truth));
  }
  // Events without truth are unusual but are data all the same: keep them.
  if (log.truth || !log.events.empty()) {
    events_file = std::string(kEventsFile);
    write_file_in(root, *events_file, detail::format_events_csv(log.events));
  }
  Manifest manifest = log.manifest;
  manifest.sensors.clear();
  for (const auto& sensor : log.sensors) {
    manifest.sensors.push_back(sensor.info);
    manifest.sensors.back().file = effective_file(sensor.info);
  }
  const std::string_view version =
      manifest.navtune_version.empty() ? std::string_view(kVersion) : manifest.navtune_version;
  detail::write_text_file(root / kManifestFile, detail::format_manifest(manifest, version, truth_file, events_file));
}

/// Absolute, normalised, without a trailing separator ("out/" and "out" are the same log).
fs::path normalise_target(const fs::path& dir) {
  fs::path target = fs::absolute(dir).lexically_normal();
  if (!target.has_filename()) target = target.parent_path();
  if (target == target.root_path() || target.filename() == "." || target.filename() == "..") {
    io_failure(dir, "not a usable directory name");
  }
  return target;
}

void write_log_unchecked(const MeasurementLog& log, const fs::path& dir, bool overwrite) {
  const fs::path target = normalise_target(dir);
  const fs::file_status status = fs::symlink_status(target);
  bool replace_existing = false;
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) io_failure(dir, "it exists and is not a directory");
    if (!fs::is_empty(target)) {
      if (!overwrite) io_failure(dir, "it already exists and is not empty (overwrite not set)");
      if (!fs::exists(target / kManifestFile)) {
        io_failure(dir,
                   "refusing to replace a non-empty directory that is not a measurement "
                   "log (it has no manifest.yaml)");
      }
      replace_existing = true;
    }
  }
  fs::create_directories(target.parent_path());
  // A simulation killed while writing leaves its temporary directory (tens of MB): clean up
  // after dead processes before adding one.
  remove_stale_partials(target);

  TemporaryDirectory temporary(make_temporary_directory(target));
  try {
    write_contents(log, temporary.path());
  } catch (const IoError& error) {
    io_failure(dir, error.what());
  }

  std::error_code error;
  if (!replace_existing) {
    // An empty `dir` is replaced by rename() itself.
    fs::rename(temporary.path(), target, error);
    if (error) io_failure(dir, "cannot rename '" + temporary.path().string() + "': " + error.message());
    temporary.release();
    return;
  }
  // Move the old log aside rather than deleting it first: if the final rename fails, it is
  // put back and nothing is lost.
  const fs::path aside = sibling_name(target, "-replaced");
  fs::rename(target, aside, error);
  if (error) io_failure(dir, "cannot move the existing log aside: " + error.message());
  fs::rename(temporary.path(), target, error);
  if (error) {
    std::error_code ignored;
    fs::rename(aside, target, ignored);
    io_failure(dir, "cannot rename '" + temporary.path().string() + "': " + error.message());
  }
  temporary.release();
  std::error_code ignored;  // the new log is in place; a leftover old copy is not a failure
  fs::remove_all(aside, ignored);
}

}  // namespace

namespace {

struct KindInfo {
  SensorKind kind;
  std::string_view name;
  std::vector<std::string> columns;
  std::vector<std::vector<int>> blocks;  // covariance blocks, as column indices
};

std::vector<int> range(int first, int count) {
  std::vector<int> columns(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) columns[static_cast<std::size_t>(i)] = first + i;
  return columns;
}

const std::vector<KindInfo>& kinds() {
  static const std::vector<KindInfo> table = {
      {SensorKind::Imu,
       "imu",
       {"roll", "pitch", "yaw", "wx", "wy", "wz", "ax", "ay", "az"},
       {range(0, 3), range(3, 3), range(6, 3)}},
      {SensorKind::Dvl, "dvl", {"vx", "vy", "vz"}, {range(0, 3)}},
      {SensorKind::Depth, "depth", {"z"}, {range(0, 1)}},
      {SensorKind::Usbl, "usbl", {"x", "y", "z"}, {range(0, 3)}},
      {SensorKind::SurfaceFix, "surface_fix", {"x", "y"}, {range(0, 2)}},
      {SensorKind::Odometry,
       "odometry",
       {"x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz", "wx", "wy", "wz"},
       {range(0, 6), range(6, 6)}},
      {SensorKind::Pose, "pose", {"x", "y", "z", "roll", "pitch", "yaw"}, {range(0, 6)}},
      {SensorKind::Twist, "twist", {"vx", "vy", "vz", "wx", "wy", "wz"}, {range(0, 6)}},
      {SensorKind::Position, "position", {"x", "y", "z"}, {range(0, 3)}},
  };
  return table;
}

const KindInfo& kind_info(SensorKind kind) {
  for (const KindInfo& info : kinds()) {
    if (info.kind == kind) return info;
  }
  return kinds().front();  // unreachable for valid enumerators
}

}  // namespace

std::string_view to_string(SensorKind kind) { return kind_info(kind).name; }

std::optional<SensorKind> sensor_kind_from_string(std::string_view text) {
  for (const KindInfo& info : kinds()) {
    if (text == info.name) return info.kind;
  }
  return std::nullopt;
}

std::string sensor_kind_names() {
  std::string names;
  for (const KindInfo& info : kinds()) names += (names.empty() ? "" : ", ") + std::string(info.name);
  return names;
}

const std::vector<std::string>& columns_for(SensorKind kind) { return kind_info(kind).columns; }

const std::vector<std::vector<int>>& covariance_blocks(SensorKind kind) { return kind_info(kind).blocks; }

const std::vector<std::string>& covariance_columns_for(SensorKind kind) {
  static const std::vector<std::vector<std::string>> names = [] {
    std::vector<std::vector<std::string>> all;
    for (const KindInfo& info : kinds()) {
      std::vector<std::string> columns;
      for (const auto& block : info.blocks) {
        for (std::size_t a = 0; a < block.size(); ++a) {
          for (std::size_t b = a; b < block.size(); ++b)
            columns.push_back("cov_" + info.columns[static_cast<std::size_t>(block[a])] + "_" +
                              info.columns[static_cast<std::size_t>(block[b])]);
        }
      }
      all.push_back(std::move(columns));
    }
    return all;
  }();
  const auto& table = kinds();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].kind == kind) return names[i];
  }
  return names.front();
}

std::vector<std::string> table_columns(const SensorInfo& info) {
  std::vector<std::string> columns = columns_for(info.kind);
  if (info.per_sample_covariance) {
    const auto& cov = covariance_columns_for(info.kind);
    columns.insert(columns.end(), cov.begin(), cov.end());
  }
  if (info.receive_times) columns.emplace_back("t_receive");
  return columns;
}

std::pair<double, double> log_span(const MeasurementLog& log) {
  double a = std::numeric_limits<double>::infinity(), b = -a;
  for (const auto& s : log.sensors) {
    if (s.table.rows() == 0) continue;
    a = std::min(a, s.table.t.front());
    b = std::max(b, s.table.t.back());
  }
  if (!(a <= b)) throw InvalidArgument("the log '" + log.manifest.scenario + "' has no samples");
  return {a, b};
}

FrameTreeFault frame_tree_fault(const FrameTransform& transform,
                                const std::function<const std::string*(const std::string&)>& parent_of) {
  if (parent_of(transform.child)) return FrameTreeFault::second_parent;
  // A loop would make the new parent a descendant of the child.
  for (const std::string* frame = &transform.parent; frame; frame = parent_of(*frame))
    if (*frame == transform.child) return FrameTreeFault::loop;
  return FrameTreeFault::none;
}

std::optional<FrameTreeConflict> first_frame_tree_conflict(const std::vector<FrameTransform>& transforms) {
  std::map<std::string, std::string> parent_of;
  const auto parent = [&](const std::string& frame) -> const std::string* {
    const auto it = parent_of.find(frame);
    return it == parent_of.end() ? nullptr : &it->second;
  };
  for (std::size_t i = 0; i < transforms.size(); ++i) {
    const FrameTreeFault fault = frame_tree_fault(transforms[i], parent);
    if (fault != FrameTreeFault::none) return FrameTreeConflict{i, fault};
    parent_of.emplace(transforms[i].child, transforms[i].parent);
  }
  return std::nullopt;
}

std::optional<SpanExcess> span_beyond_limit(const std::vector<SensorSeries>& sensors) {
  std::optional<SpanExcess> span;
  for (std::size_t s = 0; s < sensors.size(); ++s) {
    const Table& table = sensors[s].table;
    if (table.t.empty()) continue;
    // The first and last stamps, and receive times (each column in row order).
    const auto consider = [&](double first, double last, bool received) {
      if (!span) span = SpanExcess{s, s, first, last, received, received};
      if (first < span->first) span->earliest = s, span->first = first, span->first_received = received;
      if (last > span->last) span->latest = s, span->last = last, span->last_received = received;
    };
    consider(table.t.front(), table.t.back(), false);
    if (sensors[s].info.receive_times)
      consider(table.at(0, table.cols() - 1), table.at(table.rows() - 1, table.cols() - 1), true);
  }
  if (!span || span->last - span->first <= limits::kMaxDuration) return std::nullopt;
  return span;
}

MeasurementLog truncate_log(const MeasurementLog& log, double t_end) {
  MeasurementLog out = log;
  for (auto& s : out.sensors) {
    const std::size_t keep =
        static_cast<std::size_t>(std::upper_bound(s.table.t.begin(), s.table.t.end(), t_end) - s.table.t.begin());
    s.table.t.resize(keep);
    s.table.data.resize(keep * s.table.cols());
  }
  if (out.truth) {
    const std::size_t keep = static_cast<std::size_t>(
        std::upper_bound(out.truth->t.begin(), out.truth->t.end(), t_end) - out.truth->t.begin());
    out.truth->t.resize(keep);
    out.truth->data.resize(keep * out.truth->cols());
  }
  return out;
}

const SensorSeries* MeasurementLog::find(std::string_view name) const {
  for (const auto& sensor : sensors) {
    if (sensor.info.name == name) return &sensor;
  }
  return nullptr;
}

void write_log(const MeasurementLog& log, const std::filesystem::path& dir, bool overwrite) {
  check_for_write(log);
  try {
    write_log_unchecked(log, dir, overwrite);
  } catch (const fs::filesystem_error& error) {
    std::string where = error.path1().empty() ? std::string() : " ('" + error.path1().string() + "')";
    io_failure(dir, error.code().message() + where);
  }
}

MeasurementLog read_log(const std::filesystem::path& dir) {
  const fs::path manifest_path = dir / kManifestFile;
  if (!fs::is_directory(dir)) {
    throw DataError(dir.string(), 0, "measurement-log directory does not exist");
  }
  if (!fs::exists(manifest_path)) {
    throw DataError(manifest_path.string(), 0, "missing manifest: this is not a measurement-log directory");
  }
  const detail::ParsedManifest parsed =
      detail::parse_manifest(detail::read_text_file(manifest_path), manifest_path.string(), dir);

  MeasurementLog log;
  log.manifest = parsed.manifest;
  log.sensors.reserve(log.manifest.sensors.size());
  for (const SensorInfo& info : log.manifest.sensors) {
    log.sensors.push_back({info, detail::read_table_csv(dir / info.file, table_columns(info))});
    const Table& table = log.sensors.back().table;
    if (!info.receive_times) continue;
    for (std::size_t r = 1; r < table.rows(); ++r) {
      if (table.at(r, table.cols() - 1) < table.at(r - 1, table.cols() - 1))
        throw DataError((dir / info.file).string(), static_cast<int>(r) + 2,
                        "t_receive goes backwards (" + detail::format_number(table.at(r, table.cols() - 1)) +
                            " after " + detail::format_number(table.at(r - 1, table.cols() - 1)) + ")");
    }
  }
  // The log's time span over all its sensors (each file's own span is checked as it is read):
  // a filter's estimate holds frequency x span rows.
  if (const auto span = span_beyond_limit(log.sensors)) {
    const SensorSeries& latest = log.sensors[span->latest];
    throw DataError((dir / latest.info.file).string(), static_cast<int>(latest.table.rows()) + 1,
                    std::string("its last row's ") + (span->last_received ? "t_receive" : "t") + " = " +
                        detail::format_number(span->last) + " is " + detail::format_number(span->last - span->first) +
                        " s after " + log.sensors[span->earliest].info.file + " starts (" +
                        (span->first_received ? "t_receive" : "t") + " = " + detail::format_number(span->first) +
                        "); a log spans at most " + detail::format_number(limits::kMaxDuration) +
                        " s (a time-stamp error?)");
  }
  if (parsed.truth_required || fs::is_regular_file(dir / parsed.truth_file)) {
    log.truth = detail::read_table_csv(dir / parsed.truth_file, truth_columns());
  }
  if (parsed.events_required || fs::is_regular_file(dir / parsed.events_file)) {
    log.events = detail::read_events_csv(dir / parsed.events_file);
  }
  return log;
}

}  // namespace navtune::log
