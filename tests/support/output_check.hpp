#pragma once
// The outputs of a run that exited 0 hold no non-finite number (issue: an `inf` written with exit
// 0 reads as a result): every text output (CSV, YAML, JSON, Markdown) written since a time is
// split into cells and each cell compared with the spellings of infinity and NaN that C, YAML
// and JSON writers produce.
#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "support/test_paths.hpp"

namespace navtune::testing {

inline bool is_non_finite_spelling(std::string cell) {
  std::transform(cell.begin(), cell.end(), cell.begin(), [](unsigned char c) { return std::tolower(c); });
  if (!cell.empty() && (cell.front() == '+' || cell.front() == '-')) cell.erase(0, 1);
  if (!cell.empty() && cell.front() == '.') cell.erase(0, 1);  // YAML's .inf, .nan
  return cell == "inf" || cell == "infinity" || cell == "nan" || cell == "nan(ind)";
}

/// The first cell of `text` that spells infinity or NaN, as "line N: cell".
inline std::optional<std::string> first_non_finite_cell(std::string_view text) {
  constexpr std::string_view separators = ",;: \t\r\n[]{}()|=\"'";
  int line = 1;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const bool end = i == text.size() || separators.find(text[i]) != std::string_view::npos;
    if (!end) continue;
    if (i > start && is_non_finite_spelling(std::string(text.substr(start, i - start))))
      return "line " + std::to_string(line) + ": '" + std::string(text.substr(start, i - start)) + "'";
    if (i < text.size() && text[i] == '\n') ++line;
    start = i + 1;
  }
  return std::nullopt;
}

/// The first text output under `dir` written at or after `since` that holds a non-finite
/// number, as "file, line N: cell"; nothing when there is none.
inline std::optional<std::string> non_finite_output(const std::filesystem::path& dir,
                                                    std::filesystem::file_time_type since) {
  namespace fs = std::filesystem;
  constexpr std::array<std::string_view, 5> text_kinds = {".csv", ".yaml", ".yml", ".json", ".md"};
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file()) continue;
    const std::string ext = it->path().extension().string();
    if (std::find(text_kinds.begin(), text_kinds.end(), ext) == text_kinds.end()) continue;
    if (it->last_write_time() < since) continue;
    if (const auto cell = first_non_finite_cell(read_file(it->path()))) return it->path().string() + ", " + *cell;
  }
  return std::nullopt;
}

}  // namespace navtune::testing
