#include "csv.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/limits.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>

namespace navtune::log::detail {
namespace {

std::string system_reason(int error_number) { return std::generic_category().message(error_number); }

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using FileHandle = std::unique_ptr<std::FILE, FileCloser>;

/// Splits a text into lines, dropping the '\n' and a '\r' before it; counts lines from 1.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {
    // Spreadsheet programs like to start UTF-8 files with a byte-order mark.
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
  }

  bool next(std::string_view& line) {
    if (position_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', position_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(position_, end - position_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    position_ = end + 1;
    ++line_number_;
    return true;
  }

  int line_number() const { return line_number_; }

  std::size_t count_remaining_lines() const {
    const auto rest = text_.substr(std::min(position_, text_.size()));
    return static_cast<std::size_t>(std::count(rest.begin(), rest.end(), '\n')) + 1;
  }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
  int line_number_ = 0;
};

bool is_blank(std::string_view line) { return trim_blanks(line).empty(); }

std::string join_header(const std::vector<std::string>& names) {
  std::string header;
  for (const auto& name : names) {
    if (!header.empty()) header += ',';
    header += name;
  }
  return header;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        trim_blanks(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::size_t count_fields(std::string_view line) {
  return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

/// Checks that the first line is exactly `expected` (already including "t" or "kind").
void check_header(LineReader& lines, const std::string& file, const std::vector<std::string>& expected) {
  std::string_view line;
  if (!lines.next(line)) {
    throw DataError(file, 1, "empty file; expected the header '" + join_header(expected) + "'");
  }
  if (is_blank(line)) {
    throw DataError(file, 1, "blank line where the header '" + join_header(expected) + "' was expected");
  }
  const auto found = split_fields(line);
  const std::string expected_text = " (expected header '" + join_header(expected) + "')";
  const std::size_t common = std::min(found.size(), expected.size());
  for (std::size_t i = 0; i < common; ++i) {
    if (found[i] != expected[i]) {
      throw DataError(file, 1,
                      "column " + std::to_string(i + 1) + ": expected '" + expected[i] + "', found '" +
                          std::string(found[i]) + "'" + expected_text);
    }
  }
  if (found.size() < expected.size()) {
    throw DataError(file, 1, "missing column '" + expected[found.size()] + "'" + expected_text);
  }
  if (found.size() > expected.size()) {
    throw DataError(file, 1, "unexpected extra column '" + std::string(found[expected.size()]) + "'" + expected_text);
  }
}

/// Walks the data lines after the header: yields non-blank lines, allows blank lines only at
/// the end of the file.
class DataLines {
 public:
  DataLines(LineReader& lines, const std::string& file) : lines_(lines), file_(file) {}

  bool next(std::string_view& line) {
    while (lines_.next(line)) {
      if (!is_blank(line)) {
        if (first_blank_line_ != 0) {
          throw DataError(file_, first_blank_line_,
                          "blank line before more data (blank lines are only allowed at the end)");
        }
        return true;
      }
      if (first_blank_line_ == 0) first_blank_line_ = lines_.line_number();
    }
    return false;
  }

  int line_number() const { return lines_.line_number(); }

 private:
  LineReader& lines_;
  const std::string& file_;
  int first_blank_line_ = 0;
};

[[noreturn]] void throw_field_count(const std::string& file, int line, std::size_t expected, std::size_t found,
                                    const std::vector<std::string>& header) {
  throw DataError(
      file, line,
      "expected " + std::to_string(expected) + " fields (" + join_header(header) + "), found " + std::to_string(found));
}

double parse_field(std::string_view field, const std::string& file, int line, const std::string& column) {
  double value = 0.0;
  const NumberProblem problem = parse_finite_double(field, value);
  if (problem != NumberProblem::None) {
    throw DataError(file, line, "column '" + column + "': " + describe(problem, field));
  }
  return value;
}

}  // namespace

std::string_view trim_blanks(std::string_view text) {
  const auto is_blank_char = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && is_blank_char(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_blank_char(text.back())) text.remove_suffix(1);
  return text;
}

NumberProblem parse_finite_double(std::string_view text, double& value) {
  text = trim_blanks(text);
  if (text.empty()) return NumberProblem::Empty;
  // from_chars rejects a leading '+', which hand-made files sometimes carry.
  if (text.size() > 1 && text.front() == '+' && text[1] != '+' && text[1] != '-') {
    text.remove_prefix(1);
  }
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (result.ec == std::errc::result_out_of_range) return NumberProblem::OutOfRange;
  if (result.ec != std::errc() || result.ptr != end) return NumberProblem::NotANumber;
  if (!std::isfinite(value)) return NumberProblem::NotFinite;
  return NumberProblem::None;
}

std::string describe(NumberProblem problem, std::string_view text) {
  // Built by appending: GCC 12 warns spuriously (-Wrestrict) on "'" + std::string(...).
  std::string quoted = "'";
  quoted.append(trim_blanks(text));
  quoted += '\'';
  switch (problem) {
    case NumberProblem::None:
      return "valid number " + quoted;
    case NumberProblem::Empty:
      return "empty field, expected a number";
    case NumberProblem::NotANumber:
      return quoted + " is not a number";
    case NumberProblem::NotFinite:
      return quoted + " is not finite (NaN and infinity are not allowed)";
    case NumberProblem::OutOfRange:
      return quoted + " is out of the range of a double";
  }
  return quoted + " is not a number";
}

std::string read_text_file(const std::filesystem::path& path) {
  // A FIFO, socket or device would block the read or never end: refused by what it is.
  std::error_code status_error;
  const std::filesystem::file_status status = std::filesystem::status(path, status_error);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw DataError(path.string(), 0,
                    std::filesystem::is_directory(status) ? "a directory; expected a file"
                    : std::filesystem::is_fifo(status)    ? "a FIFO; expected a regular file"
                                                          : "not a regular file (a socket or device); expected a file");
  errno = 0;
  FileHandle file(std::fopen(path.c_str(), "rb"));
  if (!file) throw IoError("cannot open '" + path.string() + "': " + system_reason(errno));
  std::string content;
  std::error_code size_error;
  const auto size = std::filesystem::file_size(path, size_error);
  if (!size_error && static_cast<double>(size) > limits::kMemoryCapBytes)
    throw DataError(path.string(), 0,
                    "the file has " + std::to_string(size) + " bytes; navtune reads at most 4 GiB (core/limits.hpp)");
  if (!size_error) content.reserve(static_cast<std::size_t>(size));
  char buffer[1 << 16];
  while (true) {
    const std::size_t got = std::fread(buffer, 1, sizeof buffer, file.get());
    content.append(buffer, got);
    if (got < sizeof buffer) break;
  }
  if (std::ferror(file.get())) {
    throw IoError("cannot read '" + path.string() + "': " + system_reason(errno));
  }
  return content;
}

void write_text_file(const std::filesystem::path& path, std::string_view content) {
  errno = 0;
  std::FILE* raw = std::fopen(path.c_str(), "wb");
  if (!raw) throw IoError("cannot create '" + path.string() + "': " + system_reason(errno));
  const bool written = std::fwrite(content.data(), 1, content.size(), raw) == content.size();
  const int write_errno = errno;
  // fclose flushes: a full disk may only show up here.
  const bool closed = std::fclose(raw) == 0;
  if (!written || !closed) {
    throw IoError("cannot write '" + path.string() + "': " + system_reason(written ? errno : write_errno));
  }
}

std::string format_table_csv(const Table& table) {
  std::string out;
  // A shortest-form double is at most 24 characters, typically far fewer.
  out.reserve(32 + table.rows() * (table.cols() + 1) * 20);
  out += 't';
  for (const auto& column : table.columns) {
    out += ',';
    out += column;
  }
  out += '\n';
  const std::size_t cols = table.cols();
  for (std::size_t r = 0; r < table.rows(); ++r) {
    append_number(out, table.t[r]);
    const double* values = table.row(r);
    for (std::size_t c = 0; c < cols; ++c) {
      out += ',';
      append_number(out, values[c]);
    }
    out += '\n';
  }
  return out;
}

std::string format_events_csv(const std::vector<TruthEvent>& events) {
  std::string out = "kind,sensor,t_start,t_end\n";
  for (const auto& event : events) {
    out += event.kind;
    out += ',';
    out += event.sensor;
    out += ',';
    append_number(out, event.t_start);
    out += ',';
    append_number(out, event.t_end);
    out += '\n';
  }
  return out;
}

Table read_table_csv(const std::filesystem::path& path, const std::vector<std::string>& columns) {
  const std::string file = path.string();
  const std::string text = read_text_file(path);
  LineReader lines(text);

  std::vector<std::string> header;
  header.reserve(columns.size() + 1);
  header.emplace_back("t");
  header.insert(header.end(), columns.begin(), columns.end());
  check_header(lines, file, header);

  Table table;
  table.columns = columns;
  const std::size_t rows = lines.count_remaining_lines();
  if (rows > limits::kMaxRows)
    throw DataError(file, 0,
                    "the file has " + std::to_string(rows) + " lines; a log table holds at most " +
                        std::to_string(limits::kMaxRows) + " rows (4 GiB at 512 B a row, see core/limits.hpp)");
  table.reserve(rows);

  const std::size_t fields_per_row = header.size();
  std::vector<double> values(columns.size());
  DataLines data(lines, file);
  std::string_view line;
  bool have_previous = false;
  double previous_t = 0.0;
  while (data.next(line)) {
    const int line_number = data.line_number();
    const std::size_t found = count_fields(line);
    if (found != fields_per_row) {
      throw_field_count(file, line_number, fields_per_row, found, header);
    }
    std::size_t start = 0;
    double t = 0.0;
    for (std::size_t field = 0; field < fields_per_row; ++field) {
      std::size_t comma = line.find(',', start);
      if (comma == std::string_view::npos) comma = line.size();
      const double value = parse_field(line.substr(start, comma - start), file, line_number, header[field]);
      if (field == 0) {
        t = value;
      } else {
        values[field - 1] = value;
      }
      start = comma + 1;
    }
    if (have_previous && !(t - table.t.front() <= limits::kMaxDuration)) {
      throw DataError(file, line_number,
                      "t = " + format_number(t) + " is " + format_number(t - table.t.front()) +
                          " s after the first row's t = " + format_number(table.t.front()) + "; a log spans at most " +
                          format_number(limits::kMaxDuration) + " s (a time-stamp error?)");
    }
    if (have_previous && t < previous_t) {
      throw DataError(file, line_number,
                      "time goes backwards: t = " + format_number(t) + " after t = " + format_number(previous_t) +
                          " on the previous row");
    }
    have_previous = true;
    previous_t = t;
    table.append(t, values.data());
  }
  return table;
}

std::vector<TruthEvent> read_events_csv(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string text = read_text_file(path);
  LineReader lines(text);
  const std::vector<std::string> header = {"kind", "sensor", "t_start", "t_end"};
  check_header(lines, file, header);

  std::vector<TruthEvent> events;
  DataLines data(lines, file);
  std::string_view line;
  while (data.next(line)) {
    const int line_number = data.line_number();
    const auto fields = split_fields(line);
    if (fields.size() != header.size()) {
      throw_field_count(file, line_number, header.size(), fields.size(), header);
    }
    TruthEvent event;
    for (std::size_t i = 0; i < 2; ++i) {
      if (fields[i].empty()) {
        throw DataError(file, line_number, "column '" + header[i] + "': empty field");
      }
    }
    event.kind = std::string(fields[0]);
    event.sensor = std::string(fields[1]);
    event.t_start = parse_field(fields[2], file, line_number, header[2]);
    event.t_end = parse_field(fields[3], file, line_number, header[3]);
    if (event.t_end < event.t_start) {
      throw DataError(
          file, line_number,
          "column 't_end': " + format_number(event.t_end) + " is before t_start " + format_number(event.t_start));
    }
    events.push_back(std::move(event));
  }
  return events;
}

}  // namespace navtune::log::detail
