#include "navtune/core/error.hpp"

namespace navtune {
namespace {

std::string config_message(const std::string& file, int line, int column, const std::string& key,
                           const std::string& problem) {
  // Built with append() only: GCC 12 issues a false -Wrestrict on chained operator+ here.
  std::string msg = file;
  if (line > 0) msg.append(":").append(std::to_string(line)).append(":").append(std::to_string(column));
  msg.append(": ");
  if (!key.empty()) msg.append("'").append(key).append("': ");
  return msg.append(problem);
}

std::string data_message(const std::string& file, int line, const std::string& problem) {
  std::string msg = file;
  if (line > 0) msg.append(":").append(std::to_string(line));
  return msg.append(": ").append(problem);
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key, std::string problem)
    : Error(config_message(file, line, column, key, problem)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)) {}

DataError::DataError(std::string file, int line, std::string problem)
    : Error(data_message(file, line, problem)), file_(std::move(file)), line_(line) {}

}  // namespace navtune
