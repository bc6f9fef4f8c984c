// The strict readers every navtune file goes through: the CSV reader (full-consumption numbers,
// complete lines for resumable logs, quoted fields), the YAML front door (duplicate keys with
// both locations, nesting, aliases), and the removal of what dead processes left behind.
#include "navtune/core/error.hpp"
#include "navtune/log/csv_reader.hpp"
#include "navtune/log/table_file.hpp"
#include "navtune/log/yaml_document.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

namespace navtune::log {
namespace {

namespace fs = std::filesystem;

TEST(CsvReader, NumbersMustBeConsumedWhole) {
  double v = 0.0;
  EXPECT_TRUE(parse_number("0.5", v));
  EXPECT_TRUE(parse_number(" +2e3 ", v));
  EXPECT_EQ(v, 2000.0);
  for (const char* bad : {"", "1.5x", "1,5", "2e", "0x10", "nan", "inf", "1e999", "--1", "1 2"})
    EXPECT_FALSE(parse_number(bad, v)) << bad;
  std::uint64_t n = 0;
  EXPECT_TRUE(parse_count("18446744073709551615", n));
  for (const char* bad : {"18446744073709551616", "-1", "1.0", "1e3", ""}) EXPECT_FALSE(parse_count(bad, n)) << bad;
}

TEST(CsvReader, ATornLastLineIsDroppedOnlyForResumableLogs) {
  CsvOptions resumable;
  resumable.preamble_lines = 1;
  resumable.complete_lines_only = true;
  const CsvFile f = parse_csv_text("# log\na,b\n1,2\n3,4", "f.csv", resumable);
  EXPECT_EQ(f.records.size(), 1u);
  EXPECT_EQ(f.torn_line, 4);
  EXPECT_EQ(f.preamble.front(), "# log");
  // Without the flag the last line is a record like any other.
  CsvOptions plain;
  EXPECT_EQ(parse_csv_text("a,b\n1,2\n3,4", "f.csv", plain).records.size(), 2u);
}

TEST(CsvReader, ErrorsNameTheFileLineAndColumn) {
  CsvOptions options;
  options.header = {"a", "b"};
  try {
    const CsvFile f = parse_csv_text("a,b\n1,2\n3,4x\n", "f.csv", options);
    f.number(f.records[1], 1);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), "f.csv:3: column 'b': '4x' is not a number");
  }
  EXPECT_THROW(parse_csv_text("a,c\n", "f.csv", options), DataError);         // wrong header
  EXPECT_THROW(parse_csv_text("a,b\n1,2,3\n", "f.csv", options), DataError);  // field count
  EXPECT_THROW(parse_csv_text("a,b\n\n1,2\n", "f.csv", options), DataError);  // blank line inside
}

TEST(CsvReader, QuotedFieldsMayHoldCommas) {
  CsvOptions options;
  options.quoted_fields = true;
  const CsvFile f = parse_csv_text("id,status\nx,\"stopped, at the limit\"\ny,\"say \"\"hi\"\"\"\n", "f.csv", options);
  ASSERT_EQ(f.records.size(), 2u);
  EXPECT_EQ(f.records[0].fields[1], "stopped, at the limit");
  EXPECT_EQ(f.records[1].fields[1], "say \"hi\"");
  EXPECT_THROW(parse_csv_text("id,status\nx,\"open\n", "f.csv", options), DataError);
}

TEST(YamlDocument, DuplicateKeysNameBothLocations) {
  try {
    load_yaml_document("a: 1\nb:\n  c: 2\n  c: 3\n");
    FAIL();
  } catch (const YamlError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.column(), 3);
    EXPECT_EQ(e.key(), "b.c");
    EXPECT_NE(e.problem().find("first given at line 3, column 3"), std::string::npos) << e.problem();
  }
}

TEST(YamlDocument, NestingAliasesAndKeysAreBounded) {
  EXPECT_THROW(load_yaml_document(std::string(100, '[') + std::string(100, ']')), YamlError);
  EXPECT_THROW(load_yaml_document(std::string(20000, '[') + std::string(20000, ']')), YamlError);
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'g'; ++c)
    bomb += std::string(1, c) + ": &" + c + " [" + std::string("*") + char(c - 1) + ", *" + char(c - 1) + ", *" +
            char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) +
            ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + "]\n";
  EXPECT_THROW(load_yaml_document(bomb), YamlError);
  EXPECT_THROW(load_yaml_document("? [a]\n: 1\n"), YamlError);
  EXPECT_NO_THROW(load_yaml_document(std::string(30, '[') + std::string(30, ']')));
}

TEST(StalePartials, OnlyThoseOfDeadProcessesAreRemoved) {
  testing::TempDir dir("partials");
  const fs::path target = dir / "log";
  const fs::path dead = dir / "log.partial-2147483647-0";
  const fs::path live = dir / ("log.partial-" + std::to_string(::getppid()) + "-0");
  const fs::path mine = dir / ("log.partial-" + std::to_string(::getpid()) + "-0");
  const fs::path replaced = dir / "log.partial-2147483646-1-replaced";
  const fs::path other = dir / "logbook.partial-2147483647-0";
  for (const auto& p : {dead, live, mine, replaced, other}) fs::create_directories(p / "inner");
  remove_stale_partials(target);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(mine));
  EXPECT_TRUE(fs::exists(replaced));  // the old log's only copy while `log` is missing
  EXPECT_TRUE(fs::exists(other));     // another target's
  fs::create_directories(target);
  remove_stale_partials(target);
  EXPECT_FALSE(fs::exists(replaced));
}

}  // namespace
}  // namespace navtune::log
