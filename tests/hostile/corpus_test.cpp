// The hostile-input corpus (tests/hostile/cases.txt): every line is one malformed or extreme input
// run against the real navtune executable, with the exit code and a fragment of the message it
// must give. Each case runs in a workspace of its own holding a copy of configs/, the studies
// and the committed tuned files (so that relative paths resolve as in the repository) and, when
// the case asks for it, a simulated log; its edits are applied there. tests/data is linked in,
// read only: a case that edits a recording copies it first. Besides the exit code and
// message, every failing case must leave the workspace as it found it: no partial output, no
// .partial-* leftover, no estimate.
//
// A line:   id | exit | message fragment | navtune arguments | edits
// Edits:    PATH: OP && OP ;; PATH: OP ...   (PATH relative to the workspace)
//   replace OLD => NEW   the first occurrence of OLD (an error if absent)
//   replace-all OLD => NEW
//   append TEXT | write TEXT | copy SRC | truncate N (keep N bytes) | chop N (drop the last N
//   bytes) | delete | mkdir | mkfifo (a named pipe: a reader that opens it blocks)
// In TEXT, OLD and NEW: \n newline, \r carriage return, \t tab, \\ backslash, \s space (for leading blanks), \xHH
// one byte (binary recordings), and
// {repeat N TEXT} expands to TEXT N times. In the arguments: {out} is a path that does not
// exist yet, {ws} the workspace; "log/" in a PATH or the arguments gets the simulated log
// (configs/scenarios/paper.yaml, seed 1).
#include "support/cli_runner.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace navtune {
namespace {

namespace fs = std::filesystem;

struct Case {
  int line = 0;
  std::string id;
  int exit_code = 0;
  std::string fragment, args, edits;
};

std::vector<std::string> split(const std::string& text, const std::string& separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) break;
    start = at + separator.size();
  }
  return parts;
}

std::string trim(std::string s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.back())) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && blank(s[i])) ++i;
  return s.substr(i);
}

std::string unescape(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 8, "{repeat ") == 0) {
      const std::size_t close = text.find('}', i);
      const std::string inner = text.substr(i + 8, close - i - 8);
      const std::size_t space = inner.find(' ');
      const long n = std::stol(inner.substr(0, space));
      const std::string unit = unescape(inner.substr(space + 1));
      for (long k = 0; k < n; ++k) out += unit;
      i = close;
      continue;
    }
    if (text[i] != '\\' || i + 1 == text.size()) {
      out += text[i];
      continue;
    }
    const char c = text[++i];
    if (c == 'x' && i + 2 < text.size()) {  // \xHH: one byte, for binary recordings
      out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
      i += 2;
      continue;
    }
    out += c == 'n' ? '\n' : c == 'r' ? '\r' : c == 't' ? '\t' : c == 's' ? ' ' : c;
  }
  return out;
}

std::vector<Case> load_cases() {
  std::vector<Case> cases;
  std::ifstream in(testing::source_path("tests/hostile/cases.txt"));
  std::string line;
  int number = 0;
  std::set<std::string> ids;
  while (std::getline(in, line)) {
    ++number;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto fields = split(line, " | ");
    if (fields.size() < 4 || fields.size() > 5)
      throw std::runtime_error("cases.txt:" + std::to_string(number) + ": expected 4 or 5 fields separated by ' | '");
    Case c;
    c.line = number;
    c.id = trim(fields[0]);
    c.exit_code = std::stoi(trim(fields[1]));
    c.fragment = unescape(trim(fields[2]));
    c.args = trim(fields[3]);
    if (fields.size() == 5) c.edits = trim(fields[4]);
    if (!ids.insert(c.id).second) throw std::runtime_error("cases.txt:" + std::to_string(number) + ": duplicate id");
    cases.push_back(c);
  }
  return cases;
}

void copy_tree(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

// configs/ and the studies, with the committed tuned files they start from.
void fill_workspace(const fs::path& ws) {
  copy_tree(testing::source_path("configs"), ws / "configs");
  copy_tree(testing::source_path("tuning/studies"), ws / "tuning" / "studies");
  for (const auto& entry : fs::directory_iterator(testing::source_path("tuning/tuned"))) {
    if (!entry.is_directory()) continue;
    const fs::path dir = ws / "tuning" / "tuned" / entry.path().filename();
    fs::create_directories(dir);
    for (const char* name : {"tuned.yaml", "filter.yaml", "ekf.yaml"})
      if (fs::exists(entry.path() / name)) fs::copy_file(entry.path() / name, dir / name);
  }
  // The recordings and fixtures, read only (a link: a case edits a copy it makes, never these).
  fs::create_directories(ws / "tests");
  fs::create_directory_symlink(testing::source_path("tests/data"), ws / "tests" / "data");
}

std::string read(const fs::path& p) { return testing::read_file(p); }

void apply_edit(const fs::path& ws, const std::string& edit) {
  const std::size_t colon = edit.find(": ");
  if (colon == std::string::npos) throw std::runtime_error("edit without 'PATH: ': " + edit);
  const fs::path file = ws / trim(edit.substr(0, colon));
  if (trim(edit.substr(0, colon)).rfind("tests/", 0) == 0)
    throw std::runtime_error("edit of the shared fixtures (copy them first): " + edit);
  for (const std::string& raw : split(edit.substr(colon + 2), " && ")) {
    const std::string op = trim(raw);
    const auto arg = [&](const char* verb) { return op.substr(std::string(verb).size() + 1); };
    if (op.rfind("replace-all ", 0) == 0 || op.rfind("replace ", 0) == 0) {
      const bool all = op.rfind("replace-all ", 0) == 0;
      const auto parts = split(arg(all ? "replace-all" : "replace"), " => ");
      if (parts.size() != 2) throw std::runtime_error("replace needs OLD => NEW: " + op);
      const std::string from = unescape(parts[0]), to = unescape(parts[1]);
      std::string text = read(file);
      std::size_t at = text.find(from);
      if (at == std::string::npos) throw std::runtime_error("'" + from + "' not found in " + file.string());
      while (at != std::string::npos) {
        text.replace(at, from.size(), to);
        at = all ? text.find(from, at + to.size()) : std::string::npos;
      }
      testing::write_file(file, text);
    } else if (op.rfind("append ", 0) == 0) {
      testing::write_file(file, read(file) + unescape(arg("append")));
    } else if (op.rfind("write ", 0) == 0) {
      fs::create_directories(file.parent_path());
      testing::write_file(file, unescape(arg("write")));
    } else if (op.rfind("copy ", 0) == 0) {
      fs::create_directories(file.parent_path());
      fs::copy_file(ws / trim(arg("copy")), file, fs::copy_options::overwrite_existing);
    } else if (op.rfind("truncate ", 0) == 0) {
      fs::resize_file(file, std::stoul(arg("truncate")));
    } else if (op.rfind("chop ", 0) == 0) {
      fs::resize_file(file, fs::file_size(file) - std::stoul(arg("chop")));
    } else if (op == "delete") {
      fs::remove_all(file);
    } else if (op == "mkdir") {
      fs::create_directories(file);
    } else if (op == "mkfifo") {
      if (::mkfifo(file.c_str(), 0600) != 0) throw std::runtime_error("mkfifo failed: " + file.string());
    } else {
      throw std::runtime_error("unknown edit '" + op + "'");
    }
  }
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) files.insert(fs::relative(e.path(), dir).string());
  return files;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

class HostileCase : public ::testing::Test {
 public:
  explicit HostileCase(Case c) : case_(std::move(c)) {}

  void TestBody() override {
    const Case& c = case_;
    testing::TempDir scratch("hostile");
    const fs::path ws = scratch / "ws";
    fs::create_directories(ws);
    fill_workspace(ws);
    const bool needs_log = c.args.find("log/") != std::string::npos || c.args.find(" log") != std::string::npos ||
                           c.edits.find("log/") != std::string::npos;
    if (needs_log) {
      const auto made = testing::run_cli(
          "simulate " + (ws / "configs/scenarios/paper.yaml").string() + " --seed 1 -q --out " + (ws / "log").string(),
          scratch);
      ASSERT_EQ(made.exit_code, 0) << made.err;
    }
    for (const std::string& edit : split(c.edits, " ;; "))
      if (!trim(edit).empty()) apply_edit(ws, trim(edit));
    const auto before = listing(ws);
    std::string args = replace_all(c.args, "{out}", (ws / "new-output").string());
    args = replace_all(args, "{ws}", ws.string());
    const std::string cmd = "cd " + ws.string() + " && " + NAVTUNE_CLI_PATH + " " + args + " >" +
                            (scratch / "stdout.txt").string() + " 2>" + (scratch / "stderr.txt").string();
    const auto started = fs::file_time_type::clock::now();
    const int status = std::system(cmd.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    // Memory bounded by the input, not by its claims: every case's inputs are under a few MB, so
    // navtune (and the simulate that made the log) peak below 256 MB. ru_maxrss of the children is
    // the largest of any child this test process waited for (one case per process under CTest).
    rusage usage{};
    getrusage(RUSAGE_CHILDREN, &usage);
    const double peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
    std::printf("peak RSS %.1f MB\n", peak_mb);
    const std::string err = read(scratch / "stderr.txt"), out = read(scratch / "stdout.txt");
    const std::string where = "cases.txt:" + std::to_string(c.line) + " [" + c.id + "]: navtune " + args;
    EXPECT_EQ(code, c.exit_code) << where << "\nstderr: " << err << "\nstdout: " << out.substr(0, 2000);
    const std::string fragment = replace_all(c.fragment, "{ws}", ws.string());
    EXPECT_NE((err + out).find(fragment), std::string::npos)
        << where << "\nexpected the message to contain: " << fragment << "\nstderr: " << err;
    // No partial output, whatever the case.
    for (const std::string& f : listing(ws))
      EXPECT_EQ(f.find(".partial-"), std::string::npos) << where << ": left " << f;
#if !defined(__SANITIZE_ADDRESS__)  // ASan's shadow memory and quarantine multiply the RSS (257 MB for the alias bomb)
    EXPECT_LT(peak_mb, 256.0) << where << ": navtune held " << peak_mb << " MB";
#endif
    if (code == 0)
      if (const auto at = testing::non_finite_output(ws, started))
        ADD_FAILURE() << where << ": exited 0 and wrote a non-finite number: " << *at;
    if (c.exit_code != 0) {
      const auto after = listing(ws);
      for (const std::string& f : after)
        EXPECT_TRUE(before.count(f)) << where << ": a failed run left " << f << " behind";
    }
  }

 private:
  Case case_;
};

// Registered before main() runs, one test per case, so that CTest runs and reports each. The
// names have '_' for the ids' '-': CTest selects each test with --gtest_filter, where a '-' starts
// the negative patterns, so a name with one selected nothing and passed without running.
const bool registered = [] {
  for (const Case& c : load_cases()) {
    const std::string name = replace_all(c.id, "-", "_");
    ::testing::RegisterTest("HostileCorpus", name.c_str(), nullptr, nullptr, __FILE__, c.line,
                            [c]() -> ::testing::Test* { return new HostileCase(c); });
  }
  return true;
}();

TEST(HostileCorpusFile, HasAtLeastAHundredCases) { EXPECT_GE(load_cases().size(), 100u); }

}  // namespace
}  // namespace navtune
