#pragma once
// What the depth camera has seen standing on the desk, as a grid over the desk in world
// x-y (cells of cell_m; the desk level, as in the arm's base frame): per cell, how many
// depth samples fell in it between min_height_m and max_height_m above the table plane,
// and the highest of them. Its use: the obstacles the object map does not explain
// (unexplained_boxes) — an object cut by the image border, missed by the detector or not
// yet fitted is still in the way of the arm. The samples add up over every frame given: a
// frame whose pose is off smears its samples (the sessions give it mapped frames only, whose
// poses the tracker trusts). The robot's own body is not masked out: a camera that sees the
// arm would need its links removed first (the simulator does not render the arm).
#include <Eigen/Core>
#include <vector>

#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/geometry/footprint.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::slam {

struct DeskOccupancyOptions {
  Eigen::Vector2d min{0.0, -0.5}, max{1.0, 0.5};  // the grid's extent, world x-y, m
  double cell_m = 0.02;
  double min_height_m = 0.015;  // above the table: below is the table itself (and its noise)
  double max_height_m = 0.5;    // above: not on the desk
  int pixel_step = 4;           // every n-th pixel of a frame, in u and v
  int min_samples = 8;          // a cell with fewer is free (flying pixels, noise)
  double min_range_m = 0.1;     // depth nearer is not used (the gripper's fingers in front of a wrist camera)
  double max_range_m = 2.0;     // depth beyond is not used
};

// A box standing on the desk: a yawed footprint (world x-y) from bottom_z to top_z (world), m.
struct DeskBox {
  OrientedRect2 footprint;
  double bottom_z = 0.0, top_z = 0.0;
  int cells = 0;  // occupied cells it covers
};

class DeskOccupancy {
 public:
  explicit DeskOccupancy(DeskOccupancyOptions options = {});

  // Adds a frame's depth (metric, 0 or non-finite = none) seen from T_world_camera, with
  // heights measured from `table`.
  void add(const RgbdFrame& frame, const Isometry3& T_world_camera, const TablePlane& table);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int samples(int col, int row) const { return count_[index(col, row)]; }
  bool occupied(int col, int row) const { return samples(col, row) >= options_.min_samples; }
  double top_height_m(int col, int row) const { return top_[index(col, row)]; }  // above the table
  Eigen::Vector2d cell_centre(int col, int row) const;

  // The occupied cells no map object explains (a cell is explained when its centre lies in
  // an object's footprint grown by `explained_margin_m`), as 8-connected components, each
  // a box on the minimum-area rectangle of its cells, from the table (at its centre) to its
  // highest sample. Components of fewer than min_cells cells are left out.
  std::vector<DeskBox> unexplained_boxes(const ObjectMap& map, double explained_margin_m, int min_cells = 2) const;

 private:
  size_t index(int col, int row) const { return static_cast<size_t>(row) * static_cast<size_t>(cols_) + col; }
  DeskOccupancyOptions options_;
  int cols_ = 0, rows_ = 0;
  std::vector<int> count_;
  std::vector<double> top_;
  TablePlane table_;
};

}  // namespace activemap::slam
