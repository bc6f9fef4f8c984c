#pragma once
// Runs the navtune executable as a user would, from the source directory, capturing its exit
// code, stdout and stderr.
#include "support/output_check.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdlib>
#include <string>

namespace navtune::testing {

struct CliResult {
  int exit_code;
  std::string out, err;
};

/// Runs navtune; a run that exits 0 must not have written a non-finite number into any text
/// output under `scratch` (where the tests put their outputs): a test failure otherwise.
inline CliResult run_cli(const std::string& args, const TempDir& scratch) {
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string cmd = "cd " + std::string(NAVTUNE_SOURCE_DIR) + " && " + NAVTUNE_CLI_PATH + " " + args + " >" +
                          out.string() + " 2>" + err.string();
  const auto started = std::filesystem::file_time_type::clock::now();
  const int status = std::system(cmd.c_str());
  const CliResult result{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(out), read_file(err)};
  if (result.exit_code == 0)
    if (const auto where = non_finite_output(scratch.path(), started))
      ADD_FAILURE() << "navtune " << args << " exited 0 and wrote a non-finite number: " << *where;
  return result;
}

}  // namespace navtune::testing
