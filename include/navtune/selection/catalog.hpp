#pragma once
// The sensor catalog (configs/sensors/catalog.yaml): for every sensor kind the options a suite can
// be built from, each with its price, where the price and the accuracy come from, and the
// simulation parameters that model it; plus what a resurfacing costs in operations.
#include "navtune/sim/scenario_spec.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace navtune::selection {

/// The kinds, in the order a suite lists them.
enum class SensorKind { Imu, Dvl, Usbl, Depth, SurfaceFix };
inline constexpr std::size_t kKindCount = 5;
inline constexpr std::array<const char*, kKindCount> kKindNames = {"imu", "dvl", "usbl", "depth", "surface_fix"};
inline const char* kind_name(SensorKind k) { return kKindNames[static_cast<std::size_t>(k)]; }

struct Price {
  double amount = 0.0;    // in the catalog's currency
  std::string source;     // a URL or document, or "estimate"
  bool verified = false;  // read in a public source (true) or an estimate to be checked (false)
};

/// How a surface fix is obtained: the vehicle's own GPS after a resurfacing manoeuvre (stop,
/// ascend, dwell, descend: mission time lost), or a drone's camera seeing the vehicle while it
/// works (the paper's simplified periodic fix: no manoeuvre).
enum class SurfaceFixMethod { VehicleGps, DroneCamera };

struct SensorOption {
  SensorKind kind = SensorKind::Imu;
  std::string id;     // unique within its kind; used in suite names and directories
  std::string label;  // a device or class, e.g. "Water Linked DVL A50 class"
  bool none = false;  // "no sensor of this kind"
  int grade = 0;      // rank within the kind (none = 0, higher = better); monotonicity shortcut only
  Price price;
  std::string accuracy_source;  // where the noise parameters come from
  bool accuracy_verified = false;
  // Exactly the one matching `kind` is set unless `none`.
  std::optional<sim::ImuSpec> imu;
  std::optional<sim::DvlSpec> dvl;
  std::optional<sim::UsblSpec> usbl;
  std::optional<sim::DepthSpec> depth;
  std::optional<sim::SurfaceFixSpec> surface_fix;
  SurfaceFixMethod surface_method = SurfaceFixMethod::VehicleGps;  // surface fixes only
  // Mission time each fix costs, in s. Vehicle GPS: negative means "from the manoeuvre" (stop,
  // ascent, dwell, descent, restart, computed from the scenario); a drone camera: usually 0.
  double time_lost_per_fix = -1.0;
  double cost_per_hour = 0.0;  // operating cost while the mission runs (e.g. a drone pilot), per hour
};

/// What resurfacing costs: mission time lost is paid at cost_per_hour, over the planned
/// submerged mission hours of the suite's service life (so a short period is not free).
struct Operations {
  double cost_per_hour = 0.0;  // vessel and crew, in the catalog's currency per hour
  double planned_hours = 0.0;  // submerged mission hours the suite will be used for
  std::string source;          // where cost_per_hour comes from ("estimate" if so)
};

struct Catalog {
  std::filesystem::path file;
  std::string currency = "USD";
  std::vector<SensorOption> options;  // grouped by kind in file order
  Operations operations;

  std::vector<const SensorOption*> options_of(SensorKind kind) const {
    std::vector<const SensorOption*> out;
    for (const auto& o : options)
      if (o.kind == kind) out.push_back(&o);
    return out;
  }
};

}  // namespace navtune::selection
