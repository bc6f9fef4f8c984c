#include "navtune/log/table_file.hpp"

#include "csv.hpp"
#include "navtune/core/error.hpp"
#include "navtune/core/state.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>

namespace navtune::log {

const std::vector<std::string>& estimate_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c(kStateNames.begin(), kStateNames.end());
    for (auto name : kStateNames) c.push_back("var_" + std::string(name));
    return c;
  }();
  return columns;
}

std::filesystem::path partial_sibling(const std::filesystem::path& target, const std::string& suffix) {
  static std::atomic<unsigned> counter{0};
  return target.string() + ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1)) +
         suffix;
}

void remove_stale_partials(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = target.filename().string() + ".partial-";
  if (target.filename().empty()) return;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    // <pid>, then "-<n>" and an optional "-replaced" (or an extension of a figure's partial).
    const char* first = name.data() + prefix.size();
    const char* last = name.data() + name.size();
    long pid = 0;
    const auto parsed = std::from_chars(first, last, pid);
    if (parsed.ec != std::errc() || parsed.ptr == first || pid <= 0 || pid == ::getpid()) continue;
    if (parsed.ptr != last && *parsed.ptr != '-' && *parsed.ptr != '.') continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
    const bool replaced = name.size() >= 9 && name.compare(name.size() - 9, 9, "-replaced") == 0;
    if (replaced && !fs::exists(target, ec)) continue;  // the only copy of an old log
    stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

void write_text_file_atomically(const std::filesystem::path& path, const std::string& content) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  remove_stale_partials(path);
  const fs::path tmp = partial_sibling(path);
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
