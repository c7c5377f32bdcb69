#pragma once
// The desk surveyed for objects the map does not hold yet (beyond SPEC 4 and the paper).
// The object-driven utility f only values views of mapped objects, so an object that no
// init view detected (small, far, or missed by the detector) is never looked for. The
// survey keeps, per desk cell, m: the chance that an object of the smallest size to find
// sits there undetected. m starts at 1; each mapped frame that saw the cell within
// detection range (the cell's centre inside the image by margin_px, closer to the camera
// than range_m = fx * min_object_m / min_object_px) multiplies it by (1 - detect_p).
// A view's survey gain is sum over the cells it would see of m * detect_p: the expected
// number of cells it newly rules out. Occlusion is not modelled (a cell behind a tall
// object counts as seen).
#include <Eigen/Core>
#include <vector>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam::nbv {

struct DeskSurveyOptions {
  double cell_m = 0.02;         // cell side, m
  double min_object_m = 0.03;   // the smallest object to find, m
  double min_object_px = 32.0;  // the image size the detector needs of it, px
  double detect_p = 0.5;        // chance that one frame in range detects it
  double margin_px = 16.0;      // a cell this close to the image border is not seen
};

class DeskSurvey {
 public:
  DeskSurvey() = default;
  // The desk rectangle [desk_min, desk_max] (x, y in the world, m) at height desk_z.
  DeskSurvey(const Eigen::Vector2d& desk_min, const Eigen::Vector2d& desk_max, double desk_z,
             const DeskSurveyOptions& options = {});

  // A mapped frame from T_world_camera: every cell it saw in range loses detect_p of m.
  void add_frame(const Isometry3& T_world_camera, const PinholeCamera& K);
  // Expected cells the view would newly rule out (sum of m * detect_p over the cells it sees).
  double gain(const Isometry3& T_world_camera, const PinholeCamera& K) const;
  // Mean m over the desk, in [0, 1]: 1 before any frame, 0 when all is ruled out.
  double remaining() const;
  // Up to max_targets desk points (z = desk_z) around which most m is left, best first:
  // the centre of the square window of window_m with the most m, then the next window
  // clear of the ones taken. Only windows that hold at least min_mass count.
  std::vector<Eigen::Vector3d> targets(int max_targets, double window_m = 0.2, double min_mass = 1.0) const;

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double range_m(const PinholeCamera& K) const;
  double mass(int col, int row) const { return m_[static_cast<size_t>(row * cols_ + col)]; }
  Eigen::Vector3d cell_centre(int col, int row) const;

 private:
  template <class F>
  void for_each_cell_in_view(const Isometry3& T_world_camera, const PinholeCamera& K, F&& f) const;

  DeskSurveyOptions o_;
  Eigen::Vector2d min_ = Eigen::Vector2d::Zero();
  double z_ = 0.0;
  int cols_ = 0, rows_ = 0;
  std::vector<double> m_;  // row-major, row = y index
};

}  // namespace activemap::slam::nbv
