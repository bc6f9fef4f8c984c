#pragma once
// Typed errors thrown by the library at its I/O and configuration edges. The CLI turns them
// into messages and exit codes; the library itself never prints or exits.
#include <stdexcept>
#include <string>

namespace navtune {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A configuration file is wrong: names the file, line:column (1-based), the key and what was
/// expected. line == 0 means the location is unknown (for example the file is missing).
class ConfigError : public Error {
 public:
  ConfigError(std::string file, int line, int column, std::string key, std::string problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
};

/// A data file (measurement log, CSV, manifest) is malformed: names the file and line.
class DataError : public Error {
 public:
  DataError(std::string file, int line, std::string problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

/// A file could not be read or written (permissions, missing directory, disk full).
class IoError : public Error {
 public:
  using Error::Error;
};

/// A request that is valid in form but cannot be carried out (for example a mission whose legs
/// are too short for its turns).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

}  // namespace navtune
