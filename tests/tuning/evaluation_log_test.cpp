// Resuming from the evaluation log accepts a line only when it is complete: a line cut inside its
// last number keeps its field count and still parses, so only its missing '\n' tells it apart.
#include "navtune/core/error.hpp"
#include "navtune/tuning/tuner.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace navtune::tuning {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

void write_three(const fs::path& f) {
  EvaluationLog log(f, {"Q.x", "R.pose1"}, "abc", false);
  log.append({0, 0.0, {0.1, 0.2}, 0.5, {}, {}, {}});
  log.append({0, 0.0, {0.3, 0.4}, 0.25, {}, {}, {}});
  log.append({1, 5.0, {0.2, 0.3}, 4.0, {0.125, 1.0 / 3.0}, {}, {}});  // last number: 0.3333333333333333
}

TEST(EvaluationLogResume, ATearInsideTheLastNumberIsDroppedNotParsed) {
  TempDir dir("evaltorn");
  const fs::path f = dir / "evaluations.csv";
  write_three(f);
  const std::string whole = testing::read_file(f);
  ASSERT_EQ(whole.back(), '\n');
  // Cut inside 0.3333333333333333: the line still has all its fields, and "0.33" parses.
  fs::resize_file(f, whole.size() - 10);
  {
    EvaluationLog log(f, {"Q.x", "R.pose1"}, "abc", true);
    EXPECT_EQ(log.recorded(), 2u);
    EXPECT_EQ(log.find(1, {0.2, 0.3}, false), nullptr);  // evaluated again, not replayed with a torn gradient
    EXPECT_NE(log.find(0, {0.3, 0.4}, false), nullptr);
  }
  // The torn bytes are gone from the file: a later append starts on a line of its own.
  const std::string rewritten = testing::read_file(f);
  EXPECT_EQ(rewritten, whole.substr(0, whole.rfind('\n', whole.size() - 2) + 1));
}

TEST(EvaluationLogResume, ACorruptCompleteLineIsAnErrorNamingTheLineAndColumn) {
  TempDir dir("evalbad");
  const fs::path f = dir / "evaluations.csv";
  write_three(f);
  std::string text = testing::read_file(f);
  text.replace(text.find("0.25"), 4, "0.25x");
  testing::write_file(f, text);
  try {
    EvaluationLog log(f, {"Q.x", "R.pose1"}, "abc", true);
    FAIL() << "a corrupt line was accepted";
  } catch (const DataError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("column 'value': '0.25x' is not a number"), std::string::npos) << e.what();
  }
}

TEST(EvaluationLogResume, AGradientOnARowWithoutOneOrAFlagOtherThanZeroOrOneIsRefused) {
  TempDir dir("evalflag");
  const fs::path f = dir / "evaluations.csv";
  write_three(f);
  std::string text = testing::read_file(f);
  text.replace(text.find(",0,0.1,0.2,,"), 12, ",2,0.1,0.2,,");
  testing::write_file(f, text);
  EXPECT_THROW(EvaluationLog(f, {"Q.x", "R.pose1"}, "abc", true), DataError);
}

TEST(EvaluationLogResume, InfiniteAndNanObjectivesReadBack) {
  TempDir dir("evalinf");
  const fs::path f = dir / "evaluations.csv";
  {
    EvaluationLog log(f, {"Q.x"}, "abc", false);
    log.append({0, 0.0, {0.1}, std::numeric_limits<double>::infinity(), {}, {}, {}});
    log.append({0, 0.0, {0.2}, std::numeric_limits<double>::quiet_NaN(), {}, {}, {}});
  }
  EvaluationLog log(f, {"Q.x"}, "abc", true);
  ASSERT_EQ(log.recorded(), 2u);
  EXPECT_TRUE(std::isinf(log.find(0, {0.1}, false)->value));
  EXPECT_TRUE(std::isnan(log.find(0, {0.2}, false)->value));
}

// A constrained study's log carries each evaluation's measures and their gradients; a resumed run
// reads them back exactly, and a log written without them (other columns) is refused.
TEST(EvaluationLogResume, MeasuresAndTheirGradientsReadBack) {
  TempDir dir("evalmeasures");
  const fs::path f = dir / "evaluations.csv";
  const std::vector<std::string> measures = {"nees_horizontal", "nees_pose"};
  {
    EvaluationLog log(f, {"Q.x", "R.pose1"}, "abc", false, parallel::Cluster::single(), measures);
    log.append({0, 0.0, {0.1, 0.2}, 0.5, {}, {0.7, 1.0 / 3.0}, {}});
    log.append({0, 0.0, {0.3, 0.4}, 0.25, {1.5, -2.5}, {2.0, 0.9}, {{0.1, -0.2}, {1e-300, 1.0 / 7.0}}});
  }
  const std::string header = testing::read_file(f);
  EXPECT_NE(header.find(",m:nees_horizontal,m:nees_pose,gm:nees_horizontal:Q.x,gm:nees_horizontal:R.pose1,"
                        "gm:nees_pose:Q.x,gm:nees_pose:R.pose1\n"),
            std::string::npos)
      << header;
  EvaluationLog log(f, {"Q.x", "R.pose1"}, "abc", true, parallel::Cluster::single(), measures);
  ASSERT_EQ(log.recorded(), 2u);
  const Evaluation* a = log.find(0, {0.1, 0.2}, false);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->measures, (std::vector<double>{0.7, 1.0 / 3.0}));
  EXPECT_TRUE(a->measure_gradients.empty());
  const Evaluation* b = log.find(0, {0.3, 0.4}, true);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->measures, (std::vector<double>{2.0, 0.9}));
  ASSERT_EQ(b->measure_gradients.size(), 2u);
  EXPECT_EQ(b->measure_gradients[0], (std::vector<double>{0.1, -0.2}));
  EXPECT_EQ(b->measure_gradients[1], (std::vector<double>{1e-300, 1.0 / 7.0}));
  EXPECT_THROW(EvaluationLog(f, {"Q.x", "R.pose1"}, "abc", true), DataError);
}

TEST(EvaluationLogResume, ALogCutShortBeforeItsFirstRecordResumesEmpty) {
  TempDir dir("evalshort");
  const fs::path f = dir / "evaluations.csv";
  write_three(f);
  const std::string whole = testing::read_file(f);
  for (std::size_t keep : {std::size_t{0}, std::size_t{5}, whole.find('\n') + 1, whole.find('\n') + 8}) {
    testing::write_file(f, whole.substr(0, keep));
    EvaluationLog log(f, {"Q.x", "R.pose1"}, "abc", true);
    EXPECT_EQ(log.recorded(), 0u) << keep;
  }
}

// A process killed while it wrote the log through its partial sibling left no log, only the
// partial: the run that starts the log afresh removes it (pid 2147483647 exceeds any pid_max).
TEST(EvaluationLogResume, APartialLeftByADeadWriterGoesWhenTheLogStartsAfresh) {
  TempDir dir("evalpartial");
  const fs::path f = dir / "evaluations.csv";
  const fs::path dead = dir / "evaluations.csv.partial-2147483647-10";
  testing::write_file(dead, "# navtune\n");
  {
    EvaluationLog log(f, {"Q.x", "R.pose1"}, "abc", true);
    EXPECT_EQ(log.recorded(), 0u);
  }
  EXPECT_TRUE(fs::exists(f));
  EXPECT_FALSE(fs::exists(dead));
}

}  // namespace
}  // namespace navtune::tuning
