#pragma once
// Observation completeness (SPEC 3): a surface grid on the five faces of each map cuboid
// (no bottom) or, for a cylinder, its top disc and unrolled side, at 1 cm; log-odds per
// cell, prior p = 0.5. Per keyframe, a cell visible in the frame is updated: occupied
// (+0.85) when the measured surface falls in it, free (-0.4) when the camera sees through
// it; clamped to [-2.0, 3.5]. Visible = its face points toward the camera, its centre
// projects inside the image with valid sensor depth, and it is not occluded (the sensor
// depth is not more than 1 cm in front of it, and no other map solid is in front of it).
// When an object's solid changes, its grid is rebuilt and cells are carried over by
// position (each new cell takes the log-odds of the old cell nearest to it on the same
// face kind, if within one cell size). Objects that leave the map lose their grids.
// Entropy per cell H(p) = -p ln p - (1-p) ln(1-p) (nats); H_obj = sum over the cells;
// H_bar = H_obj / cells; R_o = occupied cells (p > 0.5) / cells.
#include <memory>
#include <optional>
#include <vector>

#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::slam::completeness {

struct CompletenessOptions {
  double cell_m = 0.01;
  double log_odds_occupied = 0.85;
  double log_odds_free = -0.4;
  double log_odds_min = -2.0;
  double log_odds_max = 3.5;
  double depth_tolerance_m = 0.01;
  // "Its face points toward the camera": cos of the angle between the cell's normal and
  // the ray to the camera must exceed this (0.1: faces seen at more than ~84 deg from
  // their normal, where the sensor gives no usable depth, are not counted as seen).
  double min_facing_cos = 0.1;
};

// H(p) in nats; H(0) = H(1) = 0.
double cell_entropy(double p);

struct ObjectCompleteness {
  int object_id = 0;
  int cells = 0;
  int occupied = 0;   // p > 0.5
  int free = 0;       // p < 0.5
  int unknown = 0;    // never updated (p = 0.5)
  double entropy = 0.0;             // H_obj, nats
  double normalised_entropy = 0.0;  // H_bar = H_obj / cells, in [0, ln 2]
  double occupied_ratio = 0.0;      // R_o
};

// What a candidate camera would see of one object, predicted by ray-casting the current
// map solids (z-buffer of their faces) into it.
struct PredictedObjectView {
  int object_id = 0;
  int visible_cells = 0;
  double visible_entropy = 0.0;  // sum of H(p) over the cells that would be seen, nats
  // The object's projected box in the candidate image (clipped to the image), px.
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  bool in_view = false;          // some part projects inside the image in front of the camera
};

class CompletenessMap {
 public:
  explicit CompletenessMap(CompletenessOptions options = {});

  // Re-grids changed objects, drops objects gone from `map`, then updates the cells
  // visible in this keyframe (frame.depth, frame.K at T_world_camera).
  void update(const ObjectMap& map, const RgbdFrame& frame, const Isometry3& T_world_camera);

  std::vector<ObjectCompleteness> stats() const;  // one per gridded object, by id
  std::optional<ObjectCompleteness> stats(int object_id) const;

  // Ray-cast prediction for a candidate view (no sensor involved): per object of `map`
  // that would be in view.
  std::vector<PredictedObjectView> predict(const ObjectMap& map, const Isometry3& T_world_camera,
                                           const PinholeCamera& K) const;

  // Writes entropy and completeness (R_o) into the map's objects.
  void annotate(ObjectMap& map) const;

  const CompletenessOptions& options() const { return options_; }

  struct Impl;  // defined in the .cpp files

 private:
  CompletenessOptions options_;
  std::shared_ptr<Impl> impl_;
};

}  // namespace activemap::slam::completeness
