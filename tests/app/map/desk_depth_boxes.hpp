#pragma once
// An independent measurement of the objects on a recorded desk (not the mapper): every
// depth pixel of a TUM folder back-projected with its ground-truth pose (distortion
// removed) into the ground-truth frame, the table plane fitted to the cloud (RANSAC), and
// each connected group of 1 cm cells of points standing above the table boxed (the
// minimum-area rectangle of its cells, the height of its highest points). How
// tests/data/tum_fr1_xyz_truth.yaml was measured, and how its test checks it.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace activemap::testing {

struct DeskCloudOptions {
  int frame_step = 1;  // every n-th frame of the folder
  int pixel_step = 2;  // every n-th pixel in u and v
  double max_depth_m = 2.0;
};

// The back-projected depth in the ground-truth frame (m). nullopt with *why when the folder
// cannot be read or has no ground truth.
std::optional<std::vector<Eigen::Vector3d>> groundtruth_cloud(const std::filesystem::path& tum_dir,
                                                              const DeskCloudOptions& options,
                                                              std::string* why);

struct TableFit {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, up
  double d = 0.0;                                     // n . x + d = 0
  int inliers = 0;
  double height(const Eigen::Vector3d& p) const { return normal.dot(p) + d; }
};

// The plane within 25 deg of +z with the most points within 1 cm (seeded RANSAC), refined
// by least squares on its inliers.
TableFit fit_table(const std::vector<Eigen::Vector3d>& cloud, unsigned seed = 1);

struct DepthBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the box's centre (m, ground-truth frame)
  double yaw_rad = 0.0;                              // of its x extent
  Eigen::Vector3d size =
      Eigen::Vector3d::Zero();  // full extents x, y (footprint), z (from the table), m
  int cells = 0;                // 1 cm cells
  int points = 0;
};

struct DepthBoxOptions {
  double cell_m = 0.01;
  double min_height_m = 0.012;  // points this far above the table stand on it ...
  double max_height_m = 0.45;   // ... up to this
  int min_points_per_cell = 4;
  int min_cells = 12;
  double top_quantile = 0.98;  // the box's top: this quantile of its points' heights
  // Only points whose x, y lie in this window (m, ground-truth frame; empty: everywhere).
  Eigen::AlignedBox2d window;
};

// The boxes of the connected groups of cells above the table, largest first.
std::vector<DepthBox> boxes_above_table(const std::vector<Eigen::Vector3d>& cloud,
                                        const TableFit& table, const DepthBoxOptions& options = {});

// The box of the largest group of cells above the table inside `window` (x, y, m): one
// object, measured inside a window drawn around it on the height map. nullopt: nothing.
std::optional<DepthBox> box_in_window(const std::vector<Eigen::Vector3d>& cloud,
                                      const TableFit& table, const Eigen::AlignedBox2d& window,
                                      DepthBoxOptions options = {});

struct DepthCylinder {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // m, ground-truth frame
  double diameter_m = 0.0, height_m = 0.0;
  int points = 0;
};

// A cylinder (a cup) inside `window`: the circle fitted (algebraic, Kasa) to the x, y of
// the points between band_low_m and band_high_m above the table (its wall and rim), its
// height the 0.98 quantile of the heights of the points inside that circle up to
// band_high_m + 1 cm. nullopt: fewer than 50 points in the band.
std::optional<DepthCylinder> cylinder_in_window(const std::vector<Eigen::Vector3d>& cloud,
                                                const TableFit& table,
                                                const Eigen::AlignedBox2d& window,
                                                double band_low_m, double band_high_m);

}  // namespace activemap::testing
