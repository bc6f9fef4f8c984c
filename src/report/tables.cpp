#include "navtune/report/tables.hpp"

#include "navtune/core/number_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

namespace navtune::report {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string sig(double v, int digits) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[40];
  const double a = std::abs(v);
  if (a != 0.0 && (a < 1e-3 || a >= 1e5))
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
  else
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string mean_pm(const eval::MeanCi& v, int digits) { return sig(v.mean, digits) + " ± " + sig(v.half_width, 2); }

std::string per_seed_csv(const eval::ExperimentResult& result) {
  std::string out = "label,group,seed,mse_x,mse_y,mse_z,mse_roll,mse_pitch,mse_yaw,final_position_error,nees\n";
  for (const auto& run : result.runs) {
    for (std::size_t i = 0; i < run.per_seed.size(); ++i) {
      const auto& m = run.per_seed[i];
      out += csv_field(run.label) + "," + csv_field(run.group) + "," + std::to_string(result.seeds[i]);
      for (double v : m.mse) out += "," + shortest(v);
      out += "," + shortest(m.final_position_error) + "," + shortest(m.nees_mean) + "\n";
    }
  }
  return out;
}

std::string summary_csv(const eval::ExperimentResult& result) {
  std::string out = "label,group,seeds";
  for (const char* axis : eval::kPoseAxes) out += std::string(",mse_") + axis + ",ci95_" + axis;
  out += ",final_position_error,ci95_final_position_error,nees,ci95_nees\n";
  for (const auto& run : result.runs) {
    out += csv_field(run.label) + "," + csv_field(run.group) + "," + std::to_string(run.per_seed.size());
    for (const auto& v : run.mse) out += "," + shortest(v.mean) + "," + shortest(v.half_width);
    out += "," + shortest(run.final_position_error.mean) + "," + shortest(run.final_position_error.half_width);
    out += "," + shortest(run.nees.mean) + "," + shortest(run.nees.half_width) + "\n";
  }
  return out;
}

std::string summary_markdown(const eval::ExperimentResult& result) {
  std::string out = "# " + result.name + "\n\n" + std::to_string(result.seeds.size()) +
                    " seeds per configuration; MSE per axis over the estimate at the filter's output rate, "
                    "mean ± half-width of the 95 % confidence interval of the mean (Student t).\n";
  std::vector<std::string> groups;
  for (const auto& run : result.runs)
    if (std::find(groups.begin(), groups.end(), run.group) == groups.end()) groups.push_back(run.group);
  for (const auto& group : groups) {
    if (!group.empty()) out += "\n## " + group + "\n";
    out +=
        "\n| configuration | X (m²) | Y (m²) | Z (m²) | roll (rad²) | pitch (rad²) | yaw (rad²) | final position error "
        "(m) | NEES (6 dof) |\n";
    out += "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& run : result.runs) {
      if (run.group != group) continue;
      out += "| " + run.label;
      for (const auto& v : run.mse) out += " | " + mean_pm(v);
      out += " | " + mean_pm(run.final_position_error) + " | " + mean_pm(run.nees) + " |\n";
    }
  }
  return out;
}

std::string money(double v) {
  if (!std::isfinite(v)) return sig(v);
  char buf[64];
  if (std::abs(v) < 100.0 && std::round(v) != v) {
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.0f", std::abs(v));
  std::string digits = buf, out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return (v < 0 && out != "0" ? "-" : "") + out;
}

}  // namespace navtune::report
