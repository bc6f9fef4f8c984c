// The navtune command-line front end. Only this layer prints and chooses exit codes:
//   0 success, 1 a run-time failure (I/O), 2 bad input (usage, configuration, data).
#include "commands.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/version.hpp"
#include "navtune/parallel/cluster.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"navtune: simulate, filter, tune and choose the navigation of an underwater vehicle"};
  app.set_version_flag("--version", std::string(navtune::kVersion));
  app.require_subcommand(1);
  navtune::cli::register_simulate(app);
  navtune::cli::register_filter_commands(app);
  navtune::cli::register_experiment_commands(app);
  navtune::cli::register_tuning_commands(app);
  navtune::cli::register_selection_commands(app);
  navtune::cli::register_import(app);
  navtune::cli::register_check(app);
  navtune::cli::refuse_empty_values(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : navtune::cli::kExitBadInput;
  }
  try {
    navtune::parallel::Cluster::world();  // starts MPI when an MPI launcher started navtune
  } catch (const navtune::Error& e) {
    std::cerr << "navtune: " << e.what() << "\n";
    return navtune::cli::kExitFailure;
  }
  const int code = navtune::cli::run_selected(app);
  // A failure in an MPI job ends every rank: one still waiting for this one would wait forever.
  // A failure every rank raised at once (a refused input the root checked) ends each with it.
  if (code != 0 && navtune::parallel::Cluster::world().distributed() && !navtune::parallel::failure_was_collective()) {
    std::cerr.flush();
    navtune::parallel::Cluster::world().abort(code);
  }
  return code;
}
