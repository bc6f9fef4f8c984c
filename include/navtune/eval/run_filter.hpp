#pragma once
// One filter run over one log, scored against the log's truth when it has one.
#include "navtune/eval/metrics.hpp"
#include "navtune/filter/filter_config.hpp"
#include "navtune/filter/replay.hpp"
#include "navtune/log/measurement_log.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace navtune::eval {

struct FilterRun {
  filter::MeasurementStream stream;
  filter::ReplayResult replay;
  std::optional<Metrics> metrics;  // when the log has truth
};

/// Prepares the measurements from the log's sensors only (the filter never sees truth),
/// replays them, and scores the estimate if the log carries truth.
FilterRun run_filter(const filter::FilterConfig& config, const log::MeasurementLog& log, bool keep_trace = false);

/// Why a tuned configuration may not carry over to `manifest`'s log: it was tuned on another
/// scenario, or on the same scenario with another preset (e.g. a noise-free IMU). Nothing when
/// the configuration is not a tuned one or the log matches.
std::optional<std::string> tuned_elsewhere(const filter::FilterConfig& config, const log::Manifest& manifest);

/// Writes the trace as CSV: t, part, initialized, accepted, d2, m, mask (15 characters 0/1),
/// then z_<state>, r_<state> (variance), nu_<state> (innovation), s_<state> (diag S) for the
/// 15 states, empty where the part does not measure the state.
void write_trace(const std::filesystem::path& path, const filter::MeasurementStream& stream,
                 const std::vector<filter::TraceRow>& trace);

/// How write_trace's and write_part_statistics' files begin (their header lines): what tells
/// them from a user's file of the same name.
inline constexpr std::string_view kTraceHeaderStart = "t,part,initialized,accepted,d2,m,mask";
inline constexpr std::string_view kPartStatisticsHeader = "part,updates,rejected,nis_sum,dof_sum";

/// Per-part statistics beside an estimate (part, updates, rejected, nis_sum, dof_sum), so that
/// `evaluate` can report NIS and rejections from files.
void write_part_statistics(const std::filesystem::path& path, const filter::MeasurementStream& stream,
                           const std::vector<filter::PartStatistics>& statistics);
/// Reads them back; parts and statistics in file order. Throws DataError.
void read_part_statistics(const std::filesystem::path& path, std::vector<filter::MeasurementPart>& parts,
                          std::vector<filter::PartStatistics>& statistics);

}  // namespace navtune::eval
