#include "navtune/log/csv_reader.hpp"

#include "csv.hpp"
#include "navtune/core/error.hpp"

#include <charconv>
#include <limits>

namespace navtune::log {
namespace {

std::string join(const std::vector<std::string>& fields) {
  std::string text;
  for (const auto& f : fields) text.append(text.empty() ? "" : ",").append(f);
  return text;
}

// Splits one line; false on an unterminated quote.
bool split(std::string_view line, bool quoted, std::vector<std::string>& out) {
  out.clear();
  std::string field;
  bool in_quotes = false, was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && in_quotes) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        field += c;
      }
    } else if (quoted && c == '"' && detail::trim_blanks(field).empty() && !was_quoted) {
      field.clear();
      in_quotes = was_quoted = true;
    } else if (c == ',') {
      out.emplace_back(was_quoted ? field : std::string(detail::trim_blanks(field)));
      field.clear();
      was_quoted = false;
    } else {
      if (was_quoted && c != ' ' && c != '\t') return false;  // text after a closing quote
      if (!was_quoted) field += c;
    }
  }
  if (in_quotes) return false;
  out.emplace_back(was_quoted ? field : std::string(detail::trim_blanks(field)));
  return true;
}

}  // namespace

bool parse_number(std::string_view text, double& value) {
  return detail::parse_finite_double(text, value) == detail::NumberProblem::None;
}

bool parse_count(std::string_view text, std::uint64_t& value) {
  text = detail::trim_blanks(text);
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  return !text.empty() && result.ec == std::errc() && result.ptr == end;
}

void CsvFile::fail(const CsvRecord& record, const std::string& problem) const {
  throw DataError(file, record.line, problem);
}

double CsvFile::number(const CsvRecord& record, std::size_t column) const {
  const std::string& text = record.fields.at(column);
  double value = 0.0;
  const auto problem = detail::parse_finite_double(text, value);
  if (problem != detail::NumberProblem::None)
    fail(record, "column '" + (column < header.size() ? header[column] : std::to_string(column + 1)) +
                     "': " + detail::describe(problem, text));
  return value;
}

double CsvFile::number_or(const CsvRecord& record, std::size_t column, double fallback) const {
  return detail::trim_blanks(record.fields.at(column)).empty() ? fallback : number(record, column);
}

double CsvFile::value(const CsvRecord& record, std::size_t column) const {
  const std::string& f = record.fields.at(column);
  if (f == "inf") return std::numeric_limits<double>::infinity();
  if (f == "-inf") return -std::numeric_limits<double>::infinity();
  if (f == "nan" || f == "-nan") return std::numeric_limits<double>::quiet_NaN();
  return number(record, column);
}

std::uint64_t CsvFile::count(const CsvRecord& record, std::size_t column) const {
  std::uint64_t value = 0;
  if (!parse_count(record.fields.at(column), value))
    fail(record, "column '" + (column < header.size() ? header[column] : std::to_string(column + 1)) +
                     "': expected a non-negative integer, found '" + record.fields[column] + "'");
  return value;
}

CsvFile parse_csv_text(std::string_view text, const std::string& file, const CsvOptions& options) {
  CsvFile out;
  out.file = file;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::size_t position = 0;
  int line_number = 0;
  int first_blank = 0;
  std::vector<std::string> fields;
  while (position < text.size()) {
    std::size_t end = text.find('\n', position);
    const bool complete = end != std::string_view::npos;
    if (!complete) end = text.size();
    std::string_view line = text.substr(position, end - position);
    position = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!complete && options.complete_lines_only) {
      out.torn_line = line_number;  // cut short by an interruption: not a record
      break;
    }
    if (static_cast<std::size_t>(line_number) <= options.preamble_lines) {
      out.preamble.emplace_back(line);
      continue;
    }
    const bool is_header = static_cast<std::size_t>(line_number) == options.preamble_lines + 1;
    if (detail::trim_blanks(line).empty()) {
      if (is_header) throw DataError(file, line_number, "blank line where the header was expected");
      if (first_blank == 0) first_blank = line_number;
      continue;
    }
    if (first_blank != 0)
      throw DataError(file, first_blank, "blank line before more data (blank lines are only allowed at the end)");
    if (!split(line, options.quoted_fields, fields))
      throw DataError(file, line_number, "a quoted field is not closed, or text follows its closing quote");
    if (is_header) {
      if (!options.header.empty() && fields != options.header)
        throw DataError(file, line_number,
                        "expected the header '" + join(options.header) + "', found '" + std::string(line) + "'");
      out.header = fields;
      continue;
    }
    if (options.fixed_field_count && fields.size() != out.header.size())
      throw DataError(file, line_number,
                      "expected " + std::to_string(out.header.size()) + " fields (" + join(out.header) + "), found " +
                          std::to_string(fields.size()));
    out.records.push_back({line_number, fields});
  }
  // A resumable log cut short before its header was complete holds nothing yet; any other file
  // needs its header.
  if (out.header.empty() && !options.complete_lines_only)
    throw DataError(file, line_number + 1,
                    options.header.empty() ? "no header line" : "expected the header '" + join(options.header) + "'");
  return out;
}

CsvFile read_csv_file(const std::filesystem::path& path, const CsvOptions& options) {
  return parse_csv_text(detail::read_text_file(path), path.string(), options);
}

}  // namespace navtune::log
