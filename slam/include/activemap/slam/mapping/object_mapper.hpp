#pragma once
// The object mapper (SPEC 2.2-2.6): keyframes with camera poses, detections and line
// segments in; an object map out. Per keyframe:
//   1. the points of each detection (detection_points: depth in the box or mask,
//      box-plot depth rule, 1 cm above the table plane);
//   2. data association, same class only: projected IoU >= 0.25 AND (motion IoU OR
//      Mann-Whitney U per axis OR the centroid t test); the best projected IoU wins;
//      otherwise a new object, unless the box is within 10 px of the image border
//      (then its points become a border lead, mapping/border_leads.hpp);
//      an associated detection adds its points within R_max of the object's centroid
//      (0.9 R_max after 5 observations; R_max = centroid-to-corner distance);
//   3. every object seen is re-estimated: isolation forest on its points, the shape from
//      the class table (geometric choice for unknown classes), cuboids: line-aligned
//      tight box (initial_cuboid) extended down to the table plane, slice-sparsity
//      refinement, joint optimisation in Ceres; cylinders: circle fit on the top view,
//      height from the table to the top disc's median (or the 99th height percentile);
//   4. duplicates are merged: same class, never seen in the same keyframe, 3D IoU >= 0.3
//      or the two-sample (Welch) t test on their points passing or (beyond SPEC) half the
//      smaller one's volume inside the other (a fragment from a cut-off view); objects of different
//      classes merge when most of the smaller lies inside the other (class confusion),
//      keeping the class seen more often.
// Deterministic: every random choice is seeded from options.seed and the object id.
#include <memory>
#include <string>
#include <vector>

#include "activemap/slam/eval/object_solid.hpp"
#include "activemap/slam/frames/line_segment.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/mapping/border_leads.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "activemap/slam/objects/circle_fit.hpp"
#include "activemap/slam/objects/shape_table.hpp"

namespace activemap::slam {

struct ObjectMapperOptions {
  double min_projected_iou = 0.25;
  double border_px = 10.0;          // no new object from a box this close to the border
  int min_points = 30;              // points a detection needs to count
  double voxel_m = 0.004;           // object points are kept on a voxel grid of this size
  // Beyond SPEC (issue 15, mapping/object_voxels.hpp): while an object holds more points
  // than this, the share of its voxels it keeps halves (a seeded hash of the voxel, so the
  // points stay a uniform sample of the unbudgeted ones): a cabinet seen from 2 m keeps
  // 4000-8000 points, not 80 000; the desk objects' init and orbit maps (at most 4000)
  // never reach it. 0: no budget.
  int max_object_points = 8000;
  double min_score = 0.0;           // detections below are ignored
  bool isolation_forest = true;
  // Issue 18 (mapping/incremental_isolation.hpp): each object's forest is fitted once and kept,
  // scoring only its new points, and fitted again when its points doubled or a new side
  // appeared; false: SPEC 2.4's forest fitted afresh on all its points at every refit.
  bool incremental_isolation = true;
  bool slice_refinement = true;
  bool optimise = true;
  // Objects of different classes merge when this fraction of the smaller one's volume
  // lies inside the other (a detector's class confusion; beyond SPEC 2.2).
  double confusion_overlap = 0.5;
  // A cylinder's top (objects/circle_fit.hpp): robust (the median of a closed top disc, or
  // the 99th height percentile) or the highest point, which depth noise puts 2-5 mm high.
  objects::CylinderTop cylinder_top = objects::CylinderTop::robust;
  // Beyond SPEC: a cylinder's circle from its wall points alone (objects/circle_fit.hpp),
  // and a fitted cuboid's well-sampled faces moved to their points' median
  // (objects/robust_faces.hpp); both remove a 1-3 mm bias of the noisy points' extremes.
  bool cylinder_wall_circle = true;
  bool robust_cuboid_faces = true;
  // Beyond SPEC 2.5: household objects. A cylinder class whose points clearly outline a
  // rectangle becomes a cuboid (objects::resolve_shape_with_evidence; decided again at each
  // refit once seen in two keyframes), and a tapered cylinder is as wide as its widest band
  // (fit_upright_cylinder's tapered_envelope).
  bool shape_from_evidence = true;
  // Beyond SPEC 2.2: points inside another mapped object's solid grown by this (and not
  // inside the receiving object's own) stay that object's (m; negative: off).
  double owner_margin_m = 0.005;
  // Beyond SPEC 2.6: once an object has 3 observations, a refit whose solid explains its
  // detections worse (mean projected-box IoU, objects/observation_consistency.hpp) than the
  // current one by more than the tolerance is refused: more views never make it worse than
  // what the views so far support.
  bool consistent_refits = true;
  // Beyond SPEC 2.6: an optimised cuboid that holds a smaller fraction of the object's
  // points (within 5 mm) than the initial cuboid by more than this is refused for the
  // initial one (negative: off; 0: any loss of points is refused).
  double keep_points_inside = 0.0;
  // Beyond SPEC 2.2: an object's class is the one most of its detections gave (ties: the
  // earlier). A detection of another class whose points lie mostly inside the object's solid
  // (grown by owner_margin_m) is the object, one more vote; without this (false) the first
  // detection's class stays for good, and a detector that confuses look-alike classes 20 % of
  // the time leaves about one object in six of the wrong class.
  bool class_votes = true;
  // consistent_refits: how much worse (mean projected-box IoU) a refit may explain the
  // detections; 0: never worse (0.01 let a solid drift by 0.01 a refit, view after view).
  double consistency_tolerance = 0.0;
  bool cylinder_taper = true;
  // Beyond SPEC 2.6: box sides an occluder cuts (mapping/occluded_sides.hpp) give no
  // tightness residual, and such boxes no centre term.
  bool occlusion_aware_boxes = true;
  int max_line_views = 12;          // most recent views kept per object for yaw and Ceres
  uint64_t seed = 1;
};

struct MapperFrameReport {
  int detections = 0;
  int associated = 0;
  int created = 0;
  int skipped = 0;    // no points, low score, border, ...
  int merged = 0;
  // Wall time of the stages in this keyframe, ms: object points + data association; the
  // isolation forest; the initial pose (tight box, line alignment, slice refinement or
  // the circle fit); the Ceres optimisation; the duplicate merge.
  double association_ms = 0.0, isolation_ms = 0.0, initial_pose_ms = 0.0, optimise_ms = 0.0, merge_ms = 0.0;
  int object_points = 0;           // the most points of an object re-estimated in this keyframe
  std::vector<std::string> notes;  // why detections were skipped
};

class ObjectMapper {
 public:
  ObjectMapper(objects::ShapeTable shapes, ObjectMapperOptions options = {});
  ~ObjectMapper();
  ObjectMapper(ObjectMapper&&) noexcept;
  ObjectMapper& operator=(ObjectMapper&&) noexcept;

  void set_table_plane(const TablePlane& plane);
  const TablePlane& table_plane() const;

  // One keyframe; frame.detections are its detections, `lines` its line segments.
  MapperFrameReport add_keyframe(const RgbdFrame& frame, const Isometry3& T_world_camera,
                                 const std::vector<LineSegment2>& lines);

  // The robot moved object `id` rigidly (issue 16's living map): T_new_old takes its old
  // place to the new one (world frame). Its points, solid and centroid history move with
  // it; the views of its old place (observations, line views, boxes, keyframes) are
  // dropped; until a view sees it again, the projected IoU alone associates a detection of
  // its class with it. The first keyframe after the move whose detection associates with it first
  // aligns the object's points to that view on the table (mapping/on_table_alignment: the
  // object may have slipped in the hand or settled), then adds the view as usual. False
  // when there is no such object.
  bool move_object(int id, const Isometry3& T_new_old);
  // The robot put object `id` inside object `container_id` (a block into a cup): the pair is
  // never merged (two solids cannot share space, except this way), and the object takes no
  // views from now on (it is hidden in its container; the map keeps where the robot put it).
  // False when either is unknown.
  bool set_inside(int id, int container_id);
  // The object left the desk (put away): it and its points are forgotten. False when unknown.
  bool remove_object(int id);
  // How the first view after each move aligned its object (for reports): id, shift (m),
  // turn (rad), pairs; ok false with why when the view was not aligned.
  struct MovedObjectAlignment {
    int id = 0;
    bool ok = false;
    double shift_m = 0.0, turn_rad = 0.0;
    int pairs = 0;
    std::string why;
  };
  const std::vector<MovedObjectAlignment>& moved_alignments() const;

  ObjectMap map() const;  // valid objects only
  std::vector<eval::ObjectSolid> solids() const;
  // Cut-off detections no map object explains (beyond SPEC 2.2; mapping/border_leads.hpp).
  std::vector<BorderLead> border_leads() const;
  size_t object_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace activemap::slam
