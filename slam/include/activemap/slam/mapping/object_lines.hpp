#pragma once
// Line segments that lie on objects, not on the table. The desk's own texture (wood
// grain, a tablecloth's pattern) gives long straight segments aligned with the desk,
// and inside a detection box grown by 15 px they outvote an object's edges in the yaw
// line score (SPEC 2.5), pulling every object's yaw to the desk's axes. A segment is
// kept when at least 3 of 5 points sampled along it have, within `radius_px`, a pixel
// whose depth back-projects more than `min_height_m` above the table plane.
#include <vector>

#include "activemap/slam/frames/line_segment.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::slam {

std::vector<LineSegment2> lines_off_the_table(const std::vector<LineSegment2>& lines, const RgbdFrame& frame,
                                              const Isometry3& T_world_camera, const TablePlane& table,
                                              double min_height_m = 0.01, int radius_px = 3);

}  // namespace activemap::slam
