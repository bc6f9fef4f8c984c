#pragma once
// Private to the log module: number formatting, whole-file I/O and the CSV dialect of a
// measurement log (comma separated, no quoting, header line first, "\n" line ends on write;
// "\r\n", surrounding blanks, a UTF-8 BOM and trailing blank lines tolerated on read).
#include "navtune/core/number_text.hpp"
#include "navtune/log/measurement_log.hpp"

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace navtune::log::detail {

/// Appends the shortest text that std::from_chars reads back as the identical double.
inline void append_number(std::string& out, double value) { append_shortest(out, value); }

inline void append_number(std::string& out, std::uint64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

inline std::string format_number(double value) {
  std::string text;
  append_number(text, value);
  return text;
}

/// Removes spaces and tabs on both sides.
std::string_view trim_blanks(std::string_view text);

enum class NumberProblem { None, Empty, NotANumber, NotFinite, OutOfRange };

/// Parses the whole of `text` (blanks around it allowed, a leading '+' allowed) as a finite
/// double. Locale independent.
NumberProblem parse_finite_double(std::string_view text, double& value);

/// A short human-readable reason for a NumberProblem, quoting the offending text.
std::string describe(NumberProblem problem, std::string_view text);

/// Whole-file I/O; failures throw IoError naming the path and the system's reason.
std::string read_text_file(const std::filesystem::path& path);
void write_text_file(const std::filesystem::path& path, std::string_view content);

/// "t,<columns>\n" then one line per row.
std::string format_table_csv(const Table& table);
/// "kind,sensor,t_start,t_end\n" then one line per event.
std::string format_events_csv(const std::vector<TruthEvent>& events);

/// Reads a numeric CSV whose header must be exactly "t,<columns>"; time must not decrease.
/// Throws DataError naming the file, the line and the column.
Table read_table_csv(const std::filesystem::path& path, const std::vector<std::string>& columns);
/// Reads truth_events.csv; t_end must not precede t_start.
std::vector<TruthEvent> read_events_csv(const std::filesystem::path& path);

}  // namespace navtune::log::detail
