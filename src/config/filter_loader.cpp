#include "navtune/config/filter_loader.hpp"

#include "navtune/core/limits.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/filter/frames.hpp"
#include "navtune/filter/replay.hpp"
#include "navtune/filter/ukf15.hpp"

#include "filter_fields.hpp"
#include "yaml_reader.hpp"

#include <Eigen/Eigenvalues>

#include <cstdio>
#include <numbers>
#include <regex>

namespace navtune::config {
namespace {

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

using filter::InputConfig;
using filter::InputType;

// robot_localization parameters that describe ROS plumbing (TF publication, diagnostics) and do
// not change the estimate: accepted so that a node's parameter file loads, and otherwise ignored.
const std::vector<std::string> kPlumbingKeys = {"base_link_frame_output",
                                                "publish_tf",
                                                "publish_acceleration",
                                                "print_diagnostics",
                                                "debug",
                                                "debug_out_file",
                                                "permit_corrected_publication",
                                                "transform_time_offset",
                                                "transform_timeout",
                                                "use_sim_time",
                                                "disabled_at_startup",
                                                "reset_on_time_jump"};

}  // namespace

std::optional<std::string> covariance_problem(const StateMatrix& m) {
  for (int i = 0; i < kStateSize; ++i)
    for (int j = 0; j < kStateSize; ++j)
      if (!std::isfinite(m(i, j))) return "entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is not finite";
  for (int i = 0; i < kStateSize; ++i)
    if (m(i, i) < 0.0)
      return "the diagonal entry for " + std::string(kStateNames[i]) + " is " + shortest(m(i, i)) +
             "; a variance must not be negative";
  if (!m.isApprox(m.transpose(), 1e-12)) return "the matrix is not symmetric";
  if (m.isDiagonal(0.0)) return std::nullopt;
  // Positive semi-definite, to rounding: the smallest eigenvalue may not fall below -1e-12 of
  // the largest in magnitude.
  const Eigen::SelfAdjointEigenSolver<StateMatrix> eigen(0.5 * (m + m.transpose()), Eigen::EigenvaluesOnly);
  const double smallest = eigen.eigenvalues().minCoeff();
  const double largest = eigen.eigenvalues().cwiseAbs().maxCoeff();
  if (smallest < -1e-12 * largest)
    return "the matrix is not positive semi-definite (its smallest eigenvalue is " + g(smallest) +
           "); a covariance must be";
  return std::nullopt;
}

namespace {

StateMatrix read_covariance(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || (n.size() != 15 && n.size() != 225))
    r.fail(n, key, "expected a list of 15 (diagonal) or 225 (row-major) numbers");
  StateMatrix m = StateMatrix::Zero();
  if (n.size() == 15) {
    for (int i = 0; i < 15; ++i)
      m(i, i) = r.as_double(n[i], key + "[" + std::to_string(i) + "]", Range::non_negative());
  } else {
    for (int i = 0; i < 225; ++i) m(i / 15, i % 15) = r.as_double(n[i], key + "[" + std::to_string(i) + "]");
    for (int i = 0; i < 15; ++i)
      if (m(i, i) < 0.0)
        r.fail(n[16 * i], key + "[" + std::to_string(16 * i) + "]",
               "the diagonal entry for " + std::string(kStateNames[i]) + " is " + n[16 * i].Scalar() +
                   "; a variance must not be negative");
    if (!m.isApprox(m.transpose(), 1e-12)) r.fail(n, key, "the 225 values must form a symmetric matrix");
  }
  if (const auto problem = covariance_problem(m)) r.fail(n, key, *problem);
  return m;
}

filter::StateMask read_mask(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 15)
    r.fail(n, key, "expected 15 booleans in state order (x y z roll pitch yaw vx vy vz vroll vpitch vyaw ax ay az)");
  filter::StateMask mask{};
  for (int i = 0; i < 15; ++i) {
    const std::string s = n[i].IsScalar() ? n[i].Scalar() : "";
    if (s == "true")
      mask[i] = true;
    else if (s != "false")
      r.fail(n[i], key + "[" + std::to_string(i) + "]", "expected true or false, found '" + s + "'");
  }
  return mask;
}

// map_frame, odom_frame, base_link_frame and world_frame, with robot_localization's defaults and
// its rule that the world frame is the map or the odom frame.
filter::FrameNames read_frames(const YamlReader& r, const YAML::Node& root) {
  filter::FrameNames f;
  f.map = r.get_string(root, "", "map_frame", f.map);
  f.odom = r.get_string(root, "", "odom_frame", f.odom);
  f.base_link = r.get_string(root, "", "base_link_frame", f.base_link);
  f.world = r.get_string(root, "", "world_frame", f.odom);
  for (const auto& [key, value] : {std::pair{"map_frame", f.map},
                                   {"odom_frame", f.odom},
                                   {"base_link_frame", f.base_link},
                                   {"world_frame", f.world}})
    if (value.empty()) r.fail(root[key], key, "expected a frame name");
  if (f.map == f.odom || f.map == f.base_link || f.odom == f.base_link)
    r.fail(root, "map_frame", "map_frame, odom_frame and base_link_frame must differ (robot_localization requires it)");
  if (f.world != f.map && f.world != f.odom)
    r.fail(root["world_frame"], "world_frame", "expected the map_frame or the odom_frame, found '" + f.world + "'");
  return f;
}

// tuned_on: {study, scenario, preset, recordings: [files]}, navtune's record of where it tuned.
filter::TunedOn read_tuned_on(const YamlReader& r, const YAML::Node& n) {
  if (!n.IsMap()) r.fail(n, "tuned_on", "expected {study, scenario, preset, recordings}");
  r.expect_map(n, "tuned_on", {"study", "scenario", "preset", "recordings"});
  filter::TunedOn t;
  t.study = r.get_string(n, "tuned_on", "study", "");
  t.scenario = r.get_string(n, "tuned_on", "scenario", "");
  t.preset = r.get_string(n, "tuned_on", "preset", "");
  if (const YAML::Node list = n["recordings"]; list.IsDefined()) {
    if (!list.IsSequence()) r.fail(list, "tuned_on.recordings", "expected a list of recording files");
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].IsScalar()) r.fail(list[i], "tuned_on.recordings", "expected a file name");
      t.recordings.push_back(list[i].Scalar());
    }
  }
  return t;
}

// static_transforms: [{parent, child, translation: [x, y, z], rpy: [roll, pitch, yaw] or
// rotation: [x, y, z, w]}]: what a launch file's static_transform_publisher lines give.
std::vector<log::FrameTransform> read_static_transforms(const YamlReader& r, const YAML::Node& list) {
  if (!list.IsSequence())
    r.fail(list, "static_transforms", "expected a list of {parent, child, translation, rpy or rotation}");
  std::vector<log::FrameTransform> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node t = list[k];
    const std::string path = "static_transforms[" + std::to_string(k) + "]";
    r.expect_map(t, path, {"parent", "child", "translation", "rpy", "rotation"});
    log::FrameTransform f;
    f.parent = r.get_string(t, path, "parent", "");
    f.child = r.get_string(t, path, "child", "");
    if (f.parent.empty() || f.child.empty() || f.parent == f.child)
      r.fail(t, path, "expected two different frame names, parent and child");
    const auto numbers = [&](const char* key, std::size_t n, Range range) {
      const YAML::Node v = t[key];
      if (!v.IsSequence() || v.size() != n)
        r.fail(v.IsDefined() ? v : t, YamlReader::join(path, key), "expected " + std::to_string(n) + " numbers");
      std::vector<double> out;
      for (std::size_t i = 0; i < n; ++i)
        out.push_back(r.as_double(v[i], YamlReader::join(path, key) + "[" + std::to_string(i) + "]", range));
      return out;
    };
    if (t["translation"].IsDefined()) {
      const std::vector<double> v =
          numbers("translation", 3, Range::within(-limits::kMaxCoordinate, limits::kMaxCoordinate));
      f.translation = {v[0], v[1], v[2]};
    }
    if (t["rpy"].IsDefined() && t["rotation"].IsDefined())
      r.fail(t["rotation"], YamlReader::join(path, "rotation"), "give rpy or rotation, not both");
    if (t["rpy"].IsDefined()) {
      const std::vector<double> a = numbers("rpy", 3, Range::within(-2.0 * std::numbers::pi, 2.0 * std::numbers::pi));
      f.rotation = quaternion_from_rpy(a[0], a[1], a[2]);
    } else if (t["rotation"].IsDefined()) {
      const std::vector<double> q = numbers("rotation", 4, Range{});
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (!(std::abs(norm - 1.0) <= 1e-6))
        r.fail(t["rotation"], YamlReader::join(path, "rotation"),
               "expected a unit quaternion x, y, z, w (its norm is " + g(norm) + ")");
      f.rotation = {q[0], q[1], q[2], q[3]};
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace

filter::FilterType read_node_type(const YamlReader& r, const YAML::Node& map, const std::string& path,
                                  filter::FilterType fallback) {
  if (!map["node"].IsDefined()) return fallback;
  const std::string node = r.get_string(map, path, "node", "");
  if (node == "ukf_localization_node" || node == "ukf_node") return filter::FilterType::Ukf;
  if (node == "ekf_localization_node" || node == "ekf_node") return filter::FilterType::Ekf;
  r.fail(map["node"], YamlReader::join(path, "node"),
         "expected ekf_localization_node or ukf_localization_node, found '" + node + "'");
}

filter::FilterConfig load_filter(const std::filesystem::path& file) {
  const YamlReader r(file);
  // yaml-cpp throws on some accesses to a missing key (InvalidNode): reported as a ConfigError.
  return r.guarded([&] {
    YAML::Node root = r.root();
    if (!root.IsMap()) r.fail(root, "(document)", "expected a mapping of robot_localization parameters");
    // ROS 2 parameter files nest the parameters as <node>: ros__parameters: {...}.
    std::string node_name;
    if (root.size() == 1) {
      const YAML::Node inner = root.begin()->second;
      if (inner.IsMap() && inner["ros__parameters"].IsDefined()) {
        node_name = root.begin()->first.Scalar();
        root = inner["ros__parameters"];
      }
    }
    if (!root.IsMap()) r.fail(root, "ros__parameters", "expected a mapping");

    filter::FilterConfig cfg;
    cfg.name = file.stem().string();
    const std::regex input_key(R"(^(imu|twist|pose|odom)([0-9]+)(_.*)?$)");
    std::vector<std::string> allowed = {"name",
                                        "node",
                                        "alpha",
                                        "kappa",
                                        "beta",
                                        "frequency",
                                        "sensor_timeout",
                                        "two_d_mode",
                                        "dynamic_process_noise_covariance",
                                        "gravitational_acceleration",
                                        "process_noise_covariance",
                                        "initial_estimate_covariance",
                                        "initial_state",
                                        "smooth_lagged_data",
                                        "history_length",
                                        "predict_to_current_time",
                                        "use_control",
                                        "map_frame",
                                        "odom_frame",
                                        "base_link_frame",
                                        "world_frame",
                                        "static_transforms",
                                        "tuned_on"};
    allowed.insert(allowed.end(), kPlumbingKeys.begin(), kPlumbingKeys.end());
    std::vector<std::string> input_names;
    for (const auto& kv : root) {
      const std::string key = kv.first.Scalar();
      std::smatch m;
      if (std::regex_match(key, m, input_key)) {
        const std::string base = std::string(m[1]) + std::string(m[2]);
        if (!m[3].matched) input_names.push_back(base);
        continue;
      }
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        r.fail(kv.first, key, "unknown robot_localization parameter");
    }
    cfg.name = r.get_string(root, "", "name", cfg.name);
    // Which of robot_localization's nodes the file configures: `node` (navtune's key, the node's
    // executable name), else a ROS 2 file nested under a node named ukf_*, else the EKF.
    cfg.type =
        read_node_type(r, root, "", node_name.rfind("ukf", 0) == 0 ? filter::FilterType::Ukf : filter::FilterType::Ekf);
    for (const char* key : {"alpha", "kappa", "beta"}) {
      if (cfg.type == filter::FilterType::Ekf && root[key].IsDefined())
        r.fail(root[key], key,
               "a ukf_localization_node parameter, but this file configures the EKF (set node: ukf_localization_node)");
    }
    cfg.ukf.alpha = r.get_double(root, "", "alpha", cfg.ukf.alpha, Range::positive_up_to(1e6));
    cfg.ukf.kappa = r.get_double(root, "", "kappa", cfg.ukf.kappa, Range::within(-1e6, 1e6));
    cfg.ukf.beta = r.get_double(root, "", "beta", cfg.ukf.beta, Range::within(-1e6, 1e6));
    if (cfg.type == filter::FilterType::Ukf && !(kStateSize + filter::UkfWeights(cfg.ukf).lambda > 0.0))
      r.fail(root["kappa"].IsDefined() ? root["kappa"] : root, "kappa",
             "alpha^2 (15 + kappa) must be positive (the sigma points' scale n + lambda)");
    cfg.frequency = r.get_double(root, "", "frequency", 30.0, Range::positive_up_to(limits::kMaxRate));
    cfg.sensor_timeout =
        r.get_double(root, "", "sensor_timeout", 1.0 / cfg.frequency, Range::up_to(limits::kMaxDuration));
    cfg.two_d_mode = r.get_bool(root, "", "two_d_mode", false);
    cfg.base.dynamic_process_noise_covariance = r.get_bool(root, "", "dynamic_process_noise_covariance", false);
    // robot_localization removes g R(q)^T z from an IMU's acceleration with the message's own q; an
    // IMU whose q is relative to a z-down (NED) world needs g < 0 there, so only 0 is refused.
    cfg.gravitational_acceleration = r.get_double(root, "", "gravitational_acceleration", 9.80665,
                                                  Range::within(-limits::kMaxSpeed, limits::kMaxSpeed));
    if (cfg.gravitational_acceleration == 0.0)
      r.fail(root["gravitational_acceleration"], "gravitational_acceleration",
             "expected a non-zero number (9.80665; negative for an IMU whose orientation is relative to NED)");
    if (root["process_noise_covariance"].IsDefined())
      cfg.base.process_noise_covariance =
          read_covariance(r, root["process_noise_covariance"], "process_noise_covariance");
    if (root["initial_estimate_covariance"].IsDefined())
      cfg.base.initial_estimate_covariance =
          read_covariance(r, root["initial_estimate_covariance"], "initial_estimate_covariance");
    if (const YAML::Node s = root["initial_state"]; s.IsDefined()) {
      if (!s.IsSequence() || s.size() != 15) r.fail(s, "initial_state", "expected 15 numbers in state order");
      for (int i = 0; i < 15; ++i)
        cfg.base.initial_state[i] = r.as_double(s[i], "initial_state[" + std::to_string(i) + "]");
    }
    for (const char* unsupported : {"smooth_lagged_data", "predict_to_current_time", "use_control"})
      if (r.get_bool(root, "", unsupported, false))
        r.fail(root[unsupported], unsupported, "only false is supported by navtune's replay");
    cfg.frames = read_frames(r, root);
    if (const YAML::Node t = root["static_transforms"]; t.IsDefined())
      cfg.static_transforms = read_static_transforms(r, t);
    if (const YAML::Node t = root["tuned_on"]; t.IsDefined()) cfg.tuned_on = read_tuned_on(r, t);

    for (const std::string& base : input_names) {
      InputConfig in;
      in.parameter = base;
      in.type = base.rfind("imu", 0) == 0     ? InputType::Imu
                : base.rfind("twist", 0) == 0 ? InputType::Twist
                : base.rfind("odom", 0) == 0  ? InputType::Odom
                                              : InputType::Pose;
      in.sensor = r.get_string(root, "", base.c_str(), "");
      if (in.sensor.empty()) r.fail(root[base], base, "expected the name of a sensor in the log");
      const std::string config_key = base + "_config";
      if (!root[config_key].IsDefined()) r.fail(root[base], config_key, "missing; expected 15 booleans");
      in.config = read_mask(r, root[config_key], config_key);
      std::vector<std::string> keys = {base,
                                       config_key,
                                       base + "_covariance_source",
                                       base + "_variances",
                                       base + "_covariance_scale",
                                       base + "_queue_size",
                                       base + "_nodelay"};
      const auto threshold = [&](const std::string& key) {
        keys.push_back(key);
        return r.get_double(root, "", key.c_str(), filter::kNoRejection, Range::positive());
      };
      const auto flag = [&](const std::string& key) {
        keys.push_back(key);
        return r.get_bool(root, "", key.c_str(), false);
      };
      if (in.type == InputType::Imu || in.type == InputType::Odom) {
        in.pose_rejection = threshold(base + "_pose_rejection_threshold");
        in.twist_rejection = threshold(base + "_twist_rejection_threshold");
      } else {
        in.rejection = threshold(base + "_rejection_threshold");
      }
      if (in.type == InputType::Imu) {
        in.linear_acceleration_rejection = threshold(base + "_linear_acceleration_rejection_threshold");
        in.remove_gravitational_acceleration = flag(base + "_remove_gravitational_acceleration");
      }
      // robot_localization reads _differential and _relative for every input with a pose part.
      if (in.type != InputType::Twist) {
        in.differential = flag(base + "_differential");
        in.relative = flag(base + "_relative");
        if (in.differential && in.relative)
          r.fail(root[base + "_relative"], base + "_relative",
                 "robot_localization ignores _relative when _differential is true; set only one");
      }
      if (in.type == InputType::Odom) in.pose_use_child_frame = flag(base + "_pose_use_child_frame");
      in.queue_size = static_cast<int>(r.get_uint(root, "", (base + "_queue_size").c_str(), 1, 1, 1000000));
      const std::string source = r.get_string(root, "", (base + "_covariance_source").c_str(), "automatic");
      if (source == "automatic")
        in.covariance_source = filter::CovarianceSource::Automatic;
      else if (source == "message")
        in.covariance_source = filter::CovarianceSource::Message;
      else if (source == "noise_std")
        in.covariance_source = filter::CovarianceSource::NoiseStd;
      else if (source == "reported_std")
        in.covariance_source = filter::CovarianceSource::ReportedStd;
      else if (source == "variances")
        in.covariance_source = filter::CovarianceSource::Variances;
      else
        r.fail(root[base + "_covariance_source"], base + "_covariance_source",
               "expected automatic, message, noise_std, reported_std or variances, found '" + source + "'");
      if (const YAML::Node v = root[base + "_variances"]; v.IsDefined()) {
        if (!v.IsSequence())
          r.fail(v, base + "_variances", "expected a list of variances, one per column of the sensor's file");
        for (std::size_t i = 0; i < v.size(); ++i)
          in.variances.push_back(r.as_double(v[i], base + "_variances[" + std::to_string(i) + "]",
                                             Range::up_to(limits::kMaxNoise * limits::kMaxNoise)));
        if (in.covariance_source != filter::CovarianceSource::Variances)
          r.fail(v, base + "_variances", "given, but " + base + "_covariance_source is not 'variances'");
      } else if (in.covariance_source == filter::CovarianceSource::Variances) {
        r.fail(root[base], base + "_variances", "missing; " + base + "_covariance_source is 'variances'");
      }
      in.covariance_scale =
          r.get_double(root, "", (base + "_covariance_scale").c_str(), 1.0, Range::positive_up_to(1e12));
      // Keys of this input that robot_localization would not know either.
      for (const auto& kv : root) {
        const std::string key = kv.first.Scalar();
        if (key.rfind(base + "_", 0) == 0 && std::find(keys.begin(), keys.end(), key) == keys.end())
          r.fail(kv.first, key, "unknown parameter for input " + base);
      }
      cfg.inputs.push_back(std::move(in));
    }
    if (cfg.inputs.empty()) r.fail(root, "(inputs)", "no inputs: expected imu0, twist0, pose0, ... naming log sensors");
    return cfg;
  });
}

namespace {

// The parameter a filter::prepare_measurements message is about: it starts with the input's
// parameter ("pose1: ...") or one of its keys ("pose1_config enables ...").
std::string message_key(const std::string& message, const filter::FilterConfig& cfg) {
  const std::size_t end = message.find_first_of(": ");
  const std::string key = message.substr(0, end);
  if (key == "static_transforms") return key;  // the frame tree's errors (a second parent, a loop)
  for (const filter::InputConfig& in : cfg.inputs)
    if (key == in.parameter || key.rfind(in.parameter + "_", 0) == 0) return key;
  return "";
}

}  // namespace

void check_filter_fits(const std::filesystem::path& file, const filter::FilterConfig& cfg,
                       const std::vector<log::SensorSeries>& sensors, double time_span, const std::string& span_source,
                       const std::vector<log::FrameTransform>& recorded_transforms) {
  const YamlReader r(file);
  // yaml-cpp throws on some accesses to a missing key (InvalidNode): reported as a ConfigError.
  return r.guarded([&] {
    YAML::Node root;
    root.reset(r.root());
    if (root.IsMap() && root.size() == 1) {
      const YAML::Node inner = root.begin()->second;
      if (inner.IsMap() && inner["ros__parameters"].IsDefined()) root.reset(inner["ros__parameters"]);
    }
    const auto at = [&](const std::string& key) {
      YAML::Node n;
      n.reset(root);
      if (root.IsMap() && std::as_const(root)[key].IsDefined()) n.reset(std::as_const(root)[key]);
      return n;
    };
    // The structure only: the sensors' names, kinds and declared noise, without their rows.
    std::vector<log::SensorSeries> shapes;
    for (const log::SensorSeries& s : sensors) {
      log::SensorSeries shape;
      shape.info = s.info;
      shape.table.columns = s.table.columns;
      shapes.push_back(std::move(shape));
    }
    try {
      (void)filter::prepare_measurements(cfg, shapes, recorded_transforms);
    } catch (const InvalidArgument& e) {
      const std::string key = message_key(e.what(), cfg);
      if (key.empty()) throw;
      std::string problem = e.what();
      if (problem.rfind(key + ": ", 0) == 0) problem = problem.substr(key.size() + 2);
      // A missing <in>_variances is reported at its input.
      YAML::Node n = at(key);
      if (n.IsDefined() && !(root.IsMap() && std::as_const(root)[key].IsDefined()))
        n.reset(at(key.substr(0, key.find('_'))));
      r.fail(n, key, problem + " (" + span_source + ")");
    }
    const double rows = cfg.frequency * time_span;
    if (!(rows <= static_cast<double>(limits::kMaxRows)))
      r.fail(at("frequency"), "frequency",
             g(cfg.frequency) + " Hz over " + span_source + "'s " + g(time_span) + " s gives " + g(rows) +
                 " estimate rows; an estimate holds at most " + std::to_string(limits::kMaxRows) +
                 " rows (4 GiB at 512 B a row)");
  });
}

}  // namespace navtune::config
