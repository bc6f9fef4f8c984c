#include "navtune/core/error.hpp"

namespace navtune {
namespace {

std::string config_message(const std::string& file, int line, int column, const std::string& key,
                           const std::string& problem) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line) + ":" + std::to_string(column);
  std::string msg = where + ": ";
  if (!key.empty()) msg += "'" + key + "': ";
  return msg + problem;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key,
                         std::string problem)
    : Error(config_message(file, line, column, key, problem)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)) {}

DataError::DataError(std::string file, int line, std::string problem)
    : Error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + problem),
      file_(std::move(file)),
      line_(line) {}

}  // namespace navtune
