#include "navtune/log/table_file.hpp"

#include "csv.hpp"
#include "navtune/core/error.hpp"
#include "navtune/core/state.hpp"

#include <unistd.h>

namespace navtune::log {

const std::vector<std::string>& estimate_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c(kStateNames.begin(), kStateNames.end());
    for (auto name : kStateNames) c.push_back("var_" + std::string(name));
    return c;
  }();
  return columns;
}

void write_text_file_atomically(const std::filesystem::path& path, const std::string& content) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  const fs::path tmp = path.string() + ".partial-" + std::to_string(::getpid());
  try {
    detail::write_text_file(tmp, content);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError("cannot write " + path.string() + ": " + ec.message());
  }
}

void write_table_file(const std::filesystem::path& path, const Table& table) {
  write_text_file_atomically(path, detail::format_table_csv(table));
}

Table read_table_file(const std::filesystem::path& path, const std::vector<std::string>& columns) {
  return detail::read_table_csv(path, columns);
}

}  // namespace navtune::log
