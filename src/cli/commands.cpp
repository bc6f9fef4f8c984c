#include "commands.hpp"

#include "navtune/core/error.hpp"

#include <iostream>
#include <map>

namespace navtune::cli {
namespace {
std::map<const CLI::App*, std::function<int()>>& actions() {
  static std::map<const CLI::App*, std::function<int()>> a;
  return a;
}
}  // namespace

void set_action(CLI::App* sub, std::function<int()> action) { actions()[sub] = std::move(action); }

int run_selected(CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {
    const auto it = actions().find(sub);
    if (it == actions().end()) continue;
    try {
      return it->second();
    } catch (const ConfigError& e) {
      std::cerr << "navtune: configuration error: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const DataError& e) {
      std::cerr << "navtune: data error: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const InvalidArgument& e) {
      std::cerr << "navtune: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const IoError& e) {
      std::cerr << "navtune: I/O error: " << e.what() << "\n";
      return kExitFailure;
    } catch (const std::exception& e) {
      std::cerr << "navtune: error: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  std::cerr << "navtune: no sub-command given (see --help)\n";
  return kExitBadInput;
}

}  // namespace navtune::cli
