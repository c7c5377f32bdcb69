#pragma once
// Scoring a cuboid hypothesis against the image line segments of the frames that saw the
// object (SPEC 2.5, after EAO-SLAM): project the cube's 12 edges; a line segment (both
// endpoints inside the detection box grown by 15 px, collinear pieces merged, length
// >= 15 px) supports it when its direction is within 5 deg (mod 180) of a projected edge;
// score = (N_supporting / N_lines) * (1 + 0.1 * (5 deg - mean error of supporting lines,
// in deg)). Summed over frames by the caller.
#include <optional>
#include <vector>

#include "activemap/slam/frames/line_segment.hpp"
#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/objects/image_box.hpp"
#include "activemap/slam/objects/oriented_box.hpp"

namespace activemap::slam::objects {

struct LineScoreOptions {
  double box_margin_px = 15.0;
  double min_length_px = 15.0;
  double max_angle_deg = 5.0;
  // Merging collinear pieces: direction within, both endpoints within this distance of
  // the other's line, and a gap along it no larger than.
  double merge_angle_deg = 2.0;
  double merge_distance_px = 2.0;
  double merge_gap_px = 10.0;
};

// One frame that saw the object: camera, detection and the frame's line segments.
struct LineView {
  Isometry3 T_world_camera = Isometry3::Identity();
  PinholeCamera camera;
  ImageBox detection;
  std::vector<LineSegment2> lines;  // all of the frame's, or already the object's
};

// Greedy merge of collinear pieces (longest first); the merged segment spans the pieces.
std::vector<LineSegment2> merge_collinear_segments(const std::vector<LineSegment2>& lines,
                                                   const LineScoreOptions& options = {});

// The object's lines: inside the grown box, merged, long enough.
std::vector<LineSegment2> select_object_lines(const std::vector<LineSegment2>& lines,
                                              const ImageBox& detection,
                                              const LineScoreOptions& options = {});

// Image direction angles ([0, pi)) of the box edges projected into the camera; edges
// with an end behind the camera (z < 1 cm) or projecting shorter than 1 px are left out.
// edge_index[i] gives the kBoxEdges index of angle i.
struct ProjectedEdges {
  std::vector<double> angle;
  std::vector<int> edge_index;
};
ProjectedEdges project_box_edges(const OrientedBox& box, const Isometry3& T_world_camera,
                                 const PinholeCamera& camera);

// Angle difference of two undirected directions, [0, pi/2].
double undirected_angle_difference(double a, double b);

struct LineScore {
  double score = 0.0;
  int n_lines = 0;
  int n_supporting = 0;
  double mean_error_deg = 0.0;  // over supporting lines
};

// object_lines: already selected (select_object_lines). Zero score when there are none.
LineScore line_yaw_score(const OrientedBox& box, const Isometry3& T_world_camera,
                         const PinholeCamera& camera, const std::vector<LineSegment2>& object_lines,
                         const LineScoreOptions& options = {});

// World yaw (rad) of each object line that supports a horizontal edge (one along the box
// x or y axis): the segment is back-projected onto the horizontal plane through that edge
// and its direction's angle in the world x-y plane is returned. The observations of the
// yaw term of the optimisation (SPEC 2.6, term 4).
std::vector<double> supporting_line_yaws(const OrientedBox& box, const LineView& view,
                                         const LineScoreOptions& options = {});

}  // namespace activemap::slam::objects
