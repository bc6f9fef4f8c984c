#include "navtune/eval/run_filter.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/number_text.hpp"
#include "navtune/log/csv_reader.hpp"
#include "navtune/log/table_file.hpp"

#include <charconv>
#include <cmath>

namespace navtune::eval {
namespace {

// A trace cell: a rejected update's d^2 or diag(S) may be infinite or NaN (why the gate refused
// it); such a cell is left empty rather than written as a number.
void append_finite(std::string& out, double v) {
  if (std::isfinite(v)) append_shortest(out, v);
}

}  // namespace

FilterRun run_filter(const filter::FilterConfig& config, const log::MeasurementLog& log, bool keep_trace) {
  FilterRun run;
  run.stream = filter::prepare_measurements(config, log.sensors, log.manifest.transforms);
  InnovationRecorder innovations(run.stream);
  run.replay = filter::replay(config, run.stream, keep_trace, &innovations);
  if (log.truth && !run.replay.estimate.empty()) {
    run.metrics = score(run.replay.estimate, *log.truth, run.stream.parts, run.replay.statistics);
    run.metrics->innovations = innovations.finish(run.replay.statistics);
  }
  return run;
}

void write_trace(const std::filesystem::path& path, const filter::MeasurementStream& stream,
                 const std::vector<filter::TraceRow>& trace) {
  std::string out(kTraceHeaderStart);
  for (const char* prefix : {"z_", "r_", "nu_", "s_"})
    for (auto name : kStateNames) out.append(",").append(prefix).append(name);
  out += "\n";
  out.reserve(trace.size() * 200);
  for (const filter::TraceRow& row : trace) {
    const filter::MeasurementPart& part = stream.parts[row.part];
    append_shortest(out, row.time);
    out += "," + part.name + (row.initialized_filter ? ",1," : ",0,") + (row.accepted ? "1," : "0,");
    append_finite(out, row.mahalanobis_squared);
    out += "," + std::to_string(row.measured) + ",";
    for (int k = 0; k < kStateSize; ++k) out += part.mask[k] ? '1' : '0';
    const StateVector* columns[4] = {&row.values, &row.variances, &row.innovation, &row.innovation_variance};
    for (int c = 0; c < 4; ++c) {
      for (int k = 0; k < kStateSize; ++k) {
        out += ",";
        const bool present = part.mask[k] && (c < 2 || !row.initialized_filter);
        if (present) append_finite(out, (*columns[c])[k]);
      }
    }
    out += "\n";
  }
  log::write_text_file_atomically(path, out);
}

void write_part_statistics(const std::filesystem::path& path, const filter::MeasurementStream& stream,
                           const std::vector<filter::PartStatistics>& statistics) {
  std::string out = std::string(kPartStatisticsHeader) + "\n";
  for (std::size_t p = 0; p < stream.parts.size(); ++p) {
    const auto& s = statistics[p];
    out += stream.parts[p].name + "," + std::to_string(s.updates) + "," + std::to_string(s.rejected) + ",";
    append_shortest(out, s.nis_sum);
    out += "," + std::to_string(s.dof_sum) + "\n";
  }
  log::write_text_file_atomically(path, out);
}

void read_part_statistics(const std::filesystem::path& path, std::vector<filter::MeasurementPart>& parts,
                          std::vector<filter::PartStatistics>& statistics) {
  log::CsvOptions options;
  options.header = {"part", "updates", "rejected", "nis_sum", "dof_sum"};
  const log::CsvFile csv = log::read_csv_file(path, options);
  for (const log::CsvRecord& r : csv.records) {
    filter::MeasurementPart part;
    part.name = r.fields[0];
    filter::PartStatistics s;
    s.updates = csv.count(r, 1);
    s.rejected = csv.count(r, 2);
    s.nis_sum = csv.value(r, 3);
    s.dof_sum = csv.count(r, 4);
    if (s.rejected > s.updates)
      throw DataError(csv.file, r.line,
                      "column 'rejected': " + r.fields[2] + " is more than the " + r.fields[1] + " updates");
    if (!std::isfinite(s.nis_sum) || s.nis_sum < 0.0)
      throw DataError(csv.file, r.line,
                      "column 'nis_sum': expected a finite sum of d^2 over the accepted updates, found " + r.fields[3]);
    parts.push_back(part);
    statistics.push_back(s);
  }
}

std::optional<std::string> tuned_elsewhere(const filter::FilterConfig& config, const log::Manifest& manifest) {
  if (!config.tuned_on) return std::nullopt;
  const filter::TunedOn& t = *config.tuned_on;
  const auto preset = manifest.mission.find("preset");
  const std::string log_preset = preset == manifest.mission.end() || preset->second == "none" ? "" : preset->second;
  const auto where = [](const std::string& scenario, const std::string& p) {
    return "'" + scenario + "'" + (p.empty() ? std::string() : " (preset " + p + ")");
  };
  if (t.scenario == manifest.scenario && t.preset == log_preset) return std::nullopt;
  return "this filter was tuned by study '" + t.study + "' on " + where(t.scenario, t.preset) + ", the log is " +
         where(manifest.scenario, log_preset) + ": the tuning may not carry over (tune on this scenario and preset)";
}

}  // namespace navtune::eval
