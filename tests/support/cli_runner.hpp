#pragma once
// Runs the navtune executable as a user would, from the source directory, capturing its exit
// code, stdout and stderr.
#include "support/test_paths.hpp"

#include <sys/wait.h>
#include <cstdlib>
#include <string>

namespace navtune::testing {

struct CliResult {
  int exit_code;
  std::string out, err;
};

inline CliResult run_cli(const std::string& args, const TempDir& scratch) {
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string cmd = "cd " + std::string(NAVTUNE_SOURCE_DIR) + " && " + NAVTUNE_CLI_PATH + " " + args + " >" +
                          out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(out), read_file(err)};
}

}  // namespace navtune::testing
