#include "navtune/sim/survey.hpp"
#include "navtune/config/scenario_loader.hpp"
#include "navtune/core/error.hpp"
#include "navtune/sim/simulator.hpp"
#include "navtune/sim/trajectory.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace navtune::sim {
namespace {

void expect_point(const Waypoint& p, double x, double y) {
  EXPECT_NEAR(p.x, x, 1e-9);
  EXPECT_NEAR(p.y, y, 1e-9);
}

// A simple polygon passes (convex or not); a bow-tie's crossing, a spike that touches an edge,
// and an edge that doubles back along its neighbour's line are found, naming the two edges.
TEST(Survey, CrossingEdgesFindsSelfIntersections) {
  using Edges = std::optional<std::pair<std::size_t, std::size_t>>;
  EXPECT_EQ(crossing_edges({{0, 0}, {10, 0}, {10, 5}, {0, 5}}), Edges{});
  EXPECT_EQ(crossing_edges({{0, 0}, {10, 0}, {5, 2}, {10, 5}, {0, 5}}), Edges{});  // concave
  EXPECT_EQ(crossing_edges({{0, 0}, {10, 5}, {10, 0}, {0, 5}}), (Edges{{0, 2}}));  // bow-tie
  EXPECT_EQ(crossing_edges({{0, 0}, {10, 0}, {5, 4}, {5, 0}, {0, 8}}), (Edges{{0, 2}}));
  EXPECT_EQ(crossing_edges({{0, 0}, {10, 0}, {4, 0}, {4, 6}}), (Edges{{0, 2}}));  // back along edge 0
}

TEST(Survey, RectangleLanesAreCentredAndAlternate) {
  SurveySpec s;
  s.area = rectangle_area({0, 0}, 100, 40, 0.0);
  s.lane_spacing = 10;
  s.lanes = 4;
  const auto w = survey_waypoints(s, 1.0);
  ASSERT_EQ(w.size(), 8u);
  expect_point(w[0], 0, 5);
  expect_point(w[1], 100, 5);
  expect_point(w[2], 100, 15);
  expect_point(w[3], 0, 15);
  expect_point(w[6], 100, 35);  // the fourth lane flies west
  expect_point(w[7], 0, 35);
}

TEST(Survey, MoreLanesThanTheAreaHoldsFlyBack) {
  SurveySpec s;
  s.area = rectangle_area({0, 0}, 100, 40, 0.0);
  s.lane_spacing = 10;
  s.lanes = 6;
  const auto w = survey_waypoints(s, 1.0);
  ASSERT_EQ(w.size(), 12u);
  expect_point(w[8], 0, 25);  // fifth lane: the third again, eastward
  expect_point(w[9], 100, 25);
  expect_point(w[10], 100, 15);  // sixth: the second, westward
}

TEST(Survey, DurationBoundsTheNominalPathLength) {
  // 100 m lanes joined by 10 m legs: n lanes are 110 n - 10 m; 400 s at 1 m/s hold 3 lanes (320 m).
  SurveySpec s;
  s.area = rectangle_area({0, 0}, 100, 40, 0.0);
  s.lane_spacing = 10;
  s.duration = 400.0;
  EXPECT_EQ(survey_waypoints(s, 1.0).size(), 6u);
  EXPECT_EQ(survey_waypoints(s, 0.5).size(), 2u);  // 200 m: one lane (two need 210 m)
}

TEST(Survey, PolygonLanesAreClippedToTheArea) {
  // A right triangle (0,0), (100,0), (0,100): the lane at y has x in [0, 100 - y].
  SurveySpec s;
  s.area = {{0, 0}, {100, 0}, {0, 100}};
  s.lane_spacing = 20;
  s.lanes = 2;
  const auto w = survey_waypoints(s, 1.0);
  ASSERT_EQ(w.size(), 4u);
  expect_point(w[0], 0, 10);
  expect_point(w[1], 90, 10);
  expect_point(w[2], 70, 30);
  expect_point(w[3], 0, 30);
}

TEST(Survey, HeadingRotatesTheLanes) {
  SurveySpec s;
  s.area = rectangle_area({0, 0}, 100, 40, std::numbers::pi / 2);  // lanes along +y
  s.lane_spacing = 10;
  s.lane_heading = std::numbers::pi / 2;
  s.lanes = 1;
  const auto w = survey_waypoints(s, 1.0);
  ASSERT_EQ(w.size(), 2u);
  expect_point(w[0], -5, 0);  // the width lies to the left (-x) of the heading
  expect_point(w[1], -5, 100);
}

TEST(Survey, RejectsWhatCannotBeFlown) {
  SurveySpec s;
  s.area = rectangle_area({0, 0}, 100, 5, 0.0);
  s.lane_spacing = 10;
  s.lanes = 2;
  EXPECT_THROW(survey_waypoints(s, 1.0), InvalidArgument);  // narrower than a lane
  s.area = rectangle_area({0, 0}, 100, 40, 0.0);
  s.duration = 100.0;
  EXPECT_THROW(survey_waypoints(s, 1.0), InvalidArgument);  // both lanes and duration
  s.lanes.reset();
  s.duration = 50.0;
  EXPECT_THROW(survey_waypoints(s, 1.0), InvalidArgument);  // not one lane in 50 m
}

TEST(Survey, LitterScenarioIsAnHourLongLawnmower) {
  const ScenarioSpec spec = config::load_scenario(testing::source_path("configs/scenarios/litter-survey-1h.yaml"));
  EXPECT_DOUBLE_EQ(spec.mission.depth, 27.0);  // 3 m altitude over a 30 m seabed
  const Trajectory trajectory(spec.mission, spec.resurfacing);
  EXPECT_GT(trajectory.duration(), 3000.0);
  EXPECT_LT(trajectory.duration(), 3700.0);
  // 200 m lanes 10 m apart: 1800 m of path at 0.5 m/s hold 8 lanes (1670 m; a ninth needs 1880 m),
  // joined by two turns each.
  EXPECT_EQ(spec.mission.waypoints.size(), 16u);
  EXPECT_EQ(trajectory.turn_count(), 14);
}

}  // namespace
}  // namespace navtune::sim
