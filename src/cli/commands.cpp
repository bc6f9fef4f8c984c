#include "commands.hpp"

#include "navtune/core/error.hpp"
#include "navtune/core/limits.hpp"
#include "navtune/parallel/cluster.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace navtune::cli {
namespace {
std::map<const CLI::App*, std::function<int()>>& actions() {
  static std::map<const CLI::App*, std::function<int()>> a;
  return a;
}
std::map<const CLI::App*, bool>& shared_by_ranks() {
  static std::map<const CLI::App*, bool> s;
  return s;
}
}  // namespace

void set_action(CLI::App* sub, std::function<int()> action, bool ranks_share_it) {
  actions()[sub] = std::move(action);
  shared_by_ranks()[sub] = ranks_share_it;
}

std::uint64_t integer_option(const std::string& option, const std::string& text, std::uint64_t min, std::uint64_t max) {
  std::uint64_t value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto result = std::from_chars(first, last, value);
  const std::string expected = "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (text.empty() || result.ec == std::errc::invalid_argument || result.ptr != last)
    throw InvalidArgument(option + ": " + expected + ", found '" + text + "'");
  if (result.ec == std::errc::result_out_of_range || value < min || value > max)
    throw InvalidArgument(option + ": " + expected + ", found " + text);
  return value;
}

void refuse_empty_values(CLI::App& app) {
  const CLI::Validator non_empty(
      [](std::string& value) { return value.empty() ? std::string("expected a value, found an empty string") : ""; },
      "VALUE");
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    for (CLI::Option* option : sub->get_options())
      if (option->get_expected_min() > 0) option->check(non_empty);
    refuse_empty_values(*sub);
  }
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& value) {
        double v = 0.0;
        const auto result = std::from_chars(value.data(), value.data() + value.size(), v);
        if (value.empty() || result.ec != std::errc() || result.ptr != value.data() + value.size() || !std::isfinite(v))
          return "expected a finite number, found '" + value + "'";
        return std::string();
      },
      "NUMBER");
}

unsigned threads_option(const std::string& option, const std::string& text) {
  if (text.empty()) return 0;
  return static_cast<unsigned>(integer_option(option, text, 0, limits::kMaxThreads));
}

void check_output_directory(const std::string& option, const std::filesystem::path& dir, bool must_be_empty) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw InvalidArgument(option + " '': expected a directory name");
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status))
    throw InvalidArgument(option + " '" + dir.string() + "': it exists and is not a directory");
  if (must_be_empty && !fs::is_empty(dir, ec))
    throw InvalidArgument(
        option + " '" + dir.string() +
        "': the directory exists and is not empty; choose another, or replace a log with --overwrite");
}

OutputDirectory::OutputDirectory(const std::string& option, const std::filesystem::path& dir,
                                 const std::string& command, bool force,
                                 const std::vector<std::filesystem::path>& inputs)
    : dir_(dir) {
  namespace fs = std::filesystem;
  check_output_directory(option, dir);
  std::error_code ec;
  const auto said = [&](const std::string& problem) {
    return InvalidArgument(option + " '" + dir.string() + "': " + problem);
  };
  for (const fs::path& input : inputs) {
    if (!fs::exists(input, ec) || !fs::exists(dir, ec)) continue;
    if (fs::equivalent(input, dir, ec)) throw said("it is an input of this command; choose another directory");
    const fs::path resolved_dir = fs::canonical(dir, ec), resolved_input = fs::canonical(input, ec);
    const auto [end, _] =
        std::mismatch(resolved_dir.begin(), resolved_dir.end(), resolved_input.begin(), resolved_input.end());
    if (end == resolved_dir.end())
      throw said("it holds " + input.string() + ", an input of this command; choose another directory");
  }
  const fs::path marker = dir / kOutputMarker;
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec) && !force) {
    if (!fs::is_regular_file(marker, ec))
      throw said("the directory holds files navtune did not write (it has no " + std::string(kOutputMarker) +
                 "); choose a new directory, or give --force to write into it");
    std::ifstream in(marker);
    std::string owner;
    std::getline(in, owner);
    if (owner != command)
      throw said("the directory is the output of navtune " + owner + ", not of " + command +
                 "; choose another, or give --force");
    return;
  }
  made_ = !fs::exists(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) throw IoError("cannot create " + dir.string() + ": " + ec.message());
  if (fs::exists(marker, ec)) return;
  std::ofstream out(marker);
  out << command << "\n";
  if (!out) throw IoError("cannot write " + marker.string());
  marked_ = true;
}

OutputDirectory::~OutputDirectory() {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!marked_) return;
  for (const auto& entry : fs::directory_iterator(dir_, ec))
    if (entry.path().filename() != kOutputMarker) return;  // the run wrote into it: kept
  fs::remove(dir_ / kOutputMarker, ec);
  if (made_) fs::remove(dir_, ec);
}

void check_output_file(const std::string& option, const std::filesystem::path& file,
                       const std::vector<std::filesystem::path>& protected_files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw InvalidArgument(option + " '" + file.string() + "': it is a directory; expected a file name");
  if (file.empty() || !file.has_filename())
    throw InvalidArgument(option + " '" + file.string() + "': expected a file name");
  for (const fs::path& input : protected_files)
    if (fs::exists(input, ec) && fs::exists(file, ec) && fs::equivalent(input, file, ec))
      throw InvalidArgument(option + " '" + file.string() + "': it is an input of this command (" + input.string() +
                            "); choose another file");
}

void check_replaceable_file(const std::string& option, const std::filesystem::path& file,
                            const std::vector<std::string>& signatures, bool force) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) return;
  // Opening a FIFO to read its first bytes would block: refused by what it is, --force or not.
  if (!std::filesystem::is_regular_file(status) && !std::filesystem::is_directory(status))
    throw InvalidArgument(option + " '" + file.string() +
                          "': it is not a regular file (a FIFO, socket or device); expected a file name");
  if (force) return;
  std::size_t longest = 0;
  for (const std::string& s : signatures) longest = std::max(longest, s.size());
  std::ifstream in(file, std::ios::binary);
  std::string head(longest, '\0');
  in.read(head.data(), static_cast<std::streamsize>(longest));
  head.resize(static_cast<std::size_t>(in.gcount()));
  for (const std::string& s : signatures)
    if (head.compare(0, s.size(), s) == 0) return;
  throw InvalidArgument(option + " '" + file.string() +
                        "': the file exists and is not one navtune wrote (it does not start as this output does); "
                        "choose another name, or give --force to replace it");
}

void check_input_directory(const std::string& what, const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) throw InvalidArgument(what + " '" + dir.string() + "': it does not exist");
  if (!std::filesystem::is_directory(dir, ec))
    throw InvalidArgument(what + " '" + dir.string() + "': it is not a directory");
}

int run_selected(CLI::App& app) {
  // In an MPI job the root speaks for every rank: the others fail with it (errors are collective
  // or sent to the root), so their messages would only repeat its own.
  std::ostringstream silenced;
  std::ostream& err = parallel::Cluster::world().is_root() ? std::cerr : silenced;
  for (const CLI::App* sub : app.get_subcommands()) {
    const auto it = actions().find(sub);
    if (it == actions().end()) continue;
    // A command the ranks do not share runs on the root alone (N copies would write the same files).
    if (!parallel::Cluster::world().is_root() && !shared_by_ranks()[sub]) return kExitOk;
    try {
      return it->second();
    } catch (const ConfigError& e) {
      err << "navtune: configuration error: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const DataError& e) {
      err << "navtune: data error: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const InvalidArgument& e) {
      err << "navtune: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const IoError& e) {
      err << "navtune: I/O error: " << e.what() << "\n";
      return kExitFailure;
    } catch (const std::exception& e) {
      err << "navtune: error: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  std::cerr << "navtune: no sub-command given (see --help)\n";
  return kExitBadInput;
}

}  // namespace navtune::cli
