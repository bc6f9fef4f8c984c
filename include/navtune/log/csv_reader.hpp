#pragma once
// The one strict CSV reader of navtune's files, in the log's dialect (comma separated, "\n" line
// ends, numbers in the shortest round-trip form): measurement-log tables and estimates
// (table_file.hpp) and every log navtune reads back to resume or report (the tuning evaluation
// log, the selection's outcomes, an estimate's part statistics). Numbers are parsed with
// std::from_chars over the whole field (locale independent: "1.5x", "1,5" and a truncated "1e"
// are errors), and a resumable log accepts a line only when it is complete (ends in '\n').
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace navtune::log {

/// The whole of `text` (blanks around it and a leading '+' allowed) as a finite double.
bool parse_number(std::string_view text, double& value);
/// The whole of `text` as an unsigned 64-bit integer (no sign, no exponent, no overflow).
bool parse_count(std::string_view text, std::uint64_t& value);

struct CsvOptions {
  /// Lines before the header handed back verbatim (a resumable log's "# navtune ..." line).
  std::size_t preamble_lines = 0;
  /// The header the file must have, field for field (empty: whatever the first line holds).
  std::vector<std::string> header;
  /// A resumable log: its last line, if it lacks its '\n', was cut short by an interruption and
  /// is dropped (CsvFile::torn_line says so) rather than read; a file cut short before its header
  /// (or preamble) was complete reads as holding no records, with `header` (or `preamble`) empty.
  bool complete_lines_only = false;
  /// Fields in double quotes may hold commas ("" inside them is a quote).
  bool quoted_fields = false;
  /// Also refuse rows with other field counts (otherwise the caller checks).
  bool fixed_field_count = true;
};

struct CsvRecord {
  int line = 0;  // 1-based line number in the file
  std::vector<std::string> fields;
};

struct CsvFile {
  std::string file;                   // the path, for messages
  std::vector<std::string> preamble;  // the preamble lines, without their line ends
  std::vector<std::string> header;
  std::vector<CsvRecord> records;
  int torn_line = 0;  // the line dropped as cut short, 0 when none

  /// Field `column` of `record` as a number; throws DataError naming the file, the line and the
  /// column's name. `empty_ok`: an empty field gives `fallback`.
  double number(const CsvRecord& record, std::size_t column) const;
  double number_or(const CsvRecord& record, std::size_t column, double fallback) const;
  /// A double as shortest() writes it, where inf, -inf and nan are values too (an objective or a
  /// confidence bound may be); anything else must be a number in full.
  double value(const CsvRecord& record, std::size_t column) const;
  std::uint64_t count(const CsvRecord& record, std::size_t column) const;
  [[noreturn]] void fail(const CsvRecord& record, const std::string& problem) const;
};

/// Reads a CSV file strictly: a missing file is IoError; a wrong header, a row with another
/// field count, an unterminated quote or a blank line before more data is DataError naming the
/// file and line. A UTF-8 byte-order mark and "\r\n" line ends are tolerated.
CsvFile read_csv_file(const std::filesystem::path& path, const CsvOptions& options);
/// The same for text in memory; `file` names it in errors.
CsvFile parse_csv_text(std::string_view text, const std::string& file, const CsvOptions& options);

}  // namespace navtune::log
