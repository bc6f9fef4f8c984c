#pragma once
// Survey missions as users plan them: an area (a rectangle or a polygon), lanes at a spacing and
// a heading, flown back and forth (a lawnmower) for a number of lanes or a duration. The result
// is the waypoint list the trajectory flies; its turns are the path's smooth turns.
#include "navtune/sim/scenario_spec.hpp"

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace navtune::sim {

/// The corners of a rectangle with one corner at `origin`, sides `length` along `heading` (rad)
/// and `width` to its left.
std::vector<Waypoint> rectangle_area(Waypoint origin, double length, double width, double heading);

/// Two edges of a closed polygon (edge i joins vertex i to vertex i + 1, the last one closes it)
/// that cross or touch although they are not neighbours; nullopt for a simple polygon. O(n^2):
/// the loader bounds n (limits::kMaxPolygonVertices).
std::optional<std::pair<std::size_t, std::size_t>> crossing_edges(const std::vector<Waypoint>& polygon);

/// The lawnmower's waypoints: lane k lies lane_spacing * (k + 1/2) across the area from its
/// first edge (perpendicular to lane_heading), clipped to the polygon's extent along that line;
/// lanes alternate direction and are joined at their ends. When every lane of the area is flown
/// and more are wanted, the pattern reverses and flies the lanes back. With `duration`, lanes
/// are added while the polyline's length stays within duration * speed (turns and accelerations
/// make the flown mission slightly longer). Throws InvalidArgument for an area with fewer than
/// three corners, a non-positive spacing or speed, or neither / both of lanes and duration, or
/// when not one lane fits.
std::vector<Waypoint> survey_waypoints(const SurveySpec& survey, double speed);

/// The same survey flown for `duration` (s) instead: its waypoints regenerated. Throws
/// InvalidArgument when the mission is not a survey.
MissionSpec with_survey_duration(const MissionSpec& mission, double duration);

}  // namespace navtune::sim
