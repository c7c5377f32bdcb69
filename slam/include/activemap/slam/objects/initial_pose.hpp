#pragma once
// Initial cuboid of an object (SPEC 2.5): roll and pitch from the table normal; yaw by
// scoring 30 candidates over [-45, 45) deg (and the minimum-area footprint rectangle)
// against the line segments of the frames that saw the object; the tight min/max box
// of the points in the chosen frame. Beyond SPEC 2.5, only yaws whose tight footprint is
// at most `max_footprint_excess` larger than the smallest candidate's may win on lines:
// lines of a texture, a neighbour or the desk can outscore the object's own edges, and a
// box turned 30 deg off a 12 x 6 cm footprint covers twice its area.
#include <Eigen/Core>
#include <vector>

#include "activemap/slam/objects/oriented_box.hpp"
#include "activemap/slam/objects/status.hpp"
#include "activemap/slam/objects/yaw_line_score.hpp"

namespace activemap::slam::objects {

struct InitialPoseOptions {
  int yaw_samples = 30;
  bool try_min_area_rect = true;
  double max_footprint_excess = 0.25;  // fraction; negative: no footprint gate (SPEC 2.5 as written)
  LineScoreOptions lines;
};

struct InitialCuboid {
  Status status = Status::ok;
  OrientedBox box;                     // tight box in the chosen frame
  double yaw = 0.0;                    // about the table normal, rad, [-pi/4, pi/4)
  double score = 0.0;                  // summed line score of the choice
  bool from_lines = false;             // false: no line evidence, the min-area rectangle was taken
  std::vector<double> candidate_yaws;  // the candidates scored (30 + min-area rectangle)
  std::vector<double> candidate_scores;  // their summed scores
};

// points_world: the object's filtered points; table_normal: up (need not be unit);
// views: the frames that saw the object (lines may be empty). Needs 4 finite points.
InitialCuboid initial_cuboid(const std::vector<Eigen::Vector3d>& points_world,
                             const Eigen::Vector3d& table_normal,
                             const std::vector<LineView>& views,
                             const InitialPoseOptions& options = {});

}  // namespace activemap::slam::objects
