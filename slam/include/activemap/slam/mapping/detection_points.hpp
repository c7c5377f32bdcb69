#pragma once
// The object points of one detection (SPEC 2.2): the valid depth pixels inside the
// detection's mask (or box when it has none), back-projected into the world; then the
// background is removed: points farther than Q3 + 1.5 IQR in camera depth (box-plot rule)
// and points within 1 cm of the table plane (or below it) are dropped; without a mask,
// only the depth-connected region that fills the box best stays (segment_box).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "activemap/slam/frames/detection.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "activemap/slam/mapping/box_segmentation.hpp"

namespace activemap::slam {

struct DetectionPointsOptions {
  int pixel_stride = 2;           // use every n-th pixel in u and v
  double min_height_m = 0.01;     // above the table plane
  double boxplot_whisker = 1.5;
  bool use_table = true;          // false when no plane is known yet
  // A detection without a mask keeps only the depth-connected region that fills its box
  // best (mapping/box_segmentation.hpp; beyond SPEC 2.2).
  bool segment_box = true;
  BoxSegmentationOptions segmentation;
};

struct DetectionPoints {
  std::vector<Eigen::Vector3d> points_world;
  int pixels_in_box = 0;     // sampled pixels inside the box / mask
  int valid_depth = 0;       // of those, with finite depth > 0
  std::string why_empty;     // set when points_world is empty
};

DetectionPoints detection_points(const RgbdFrame& frame, const Isometry3& T_world_camera,
                                 const Detection& detection, const TablePlane& table,
                                 const DetectionPointsOptions& options = {});

}  // namespace activemap::slam
