#include "activemap/slam/mapping/object_mapper.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include "activemap/slam/eval/iou_solid.hpp"
#include "activemap/slam/mapping/detection_points.hpp"
#include "activemap/slam/mapping/incremental_isolation.hpp"
#include "activemap/slam/mapping/object_lines.hpp"
#include "activemap/slam/mapping/object_voxels.hpp"
#include "activemap/slam/mapping/occluded_sides.hpp"
#include "activemap/slam/mapping/on_table_alignment.hpp"
#include "activemap/slam/objects/centroid_t_test.hpp"
#include "activemap/slam/objects/circle_fit.hpp"
#include "activemap/slam/objects/image_box.hpp"
#include "activemap/slam/objects/initial_pose.hpp"
#include "activemap/slam/objects/isolation_forest.hpp"
#include "activemap/slam/objects/mann_whitney.hpp"
#include "activemap/slam/objects/motion_iou.hpp"
#include "activemap/slam/objects/observation_consistency.hpp"
#include "activemap/slam/objects/optimise_object.hpp"
#include "activemap/slam/objects/projected_iou.hpp"
#include "activemap/slam/objects/robust_faces.hpp"
#include "activemap/slam/objects/slice_refinement.hpp"
#include "activemap/slam/objects/tight_box.hpp"
#include "activemap/slam/objects/welch_t_test.hpp"
#include "activemap/slam/objects/yaw_line_score.hpp"

namespace activemap::slam {

namespace {
using objects::ImageBox;
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

struct StageTimes {
  double isolation_ms = 0.0, initial_pose_ms = 0.0, optimise_ms = 0.0;
};
using objects::OrientedBox;
constexpr double kInsideMargin_m = 0.005;  // a point this close outside a box counts as inside

struct Track {
  int id = 0;
  std::string class_name;
  std::map<std::string, int> class_votes;  // detections associated to it, by class
  ObjectShape shape = ObjectShape::unknown;
  bool shape_stale = false;  // its class changed: the shape is resolved again at the next refit
  ObjectVoxels voxels;  // one point per voxel, the grid bounded by the points budget
  IncrementalIsolation isolation;  // its forest and its points' scores (options.incremental_isolation)
  objects::CylinderCircles circles;  // its last cylinder fit's circles: the next one starts there
  std::vector<Eigen::Vector3d> centroid_history;
  std::vector<objects::ObjectObservation> observations;
  std::vector<objects::LineView> line_views;
  std::set<uint64_t> keyframes;  // keyframe numbers it was seen in
  std::optional<ImageBox> box_t1, box_t2;  // its boxes in the previous two keyframes
  uint64_t last_keyframe = 0;
  OrientedBox box;
  bool box_valid = false;
  // The initial cuboid of the last refit and whether its box came from the optimisation
  // (the warm start's test: has little changed since?).
  std::optional<OrientedBox> last_initial;
  bool box_optimised = false;
  bool moved = false;  // moved by the robot and not seen since (move_object)
  int inside_of = -1;  // put inside this object by the robot (set_inside)

  // Sorted by (x, y, z): a deterministic order.
  const std::vector<Eigen::Vector3d>& points() const { return voxels.points(); }
  Eigen::Vector3d centroid() const { return voxels.centroid(); }
};

Eigen::Vector3d mean_of(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts) c += p;
  return pts.empty() ? c : Eigen::Vector3d(c / static_cast<double>(pts.size()));
}

// Distance (m) by which p lies outside the track's solid (<= 0 inside): a box in its own
// frame, a cylinder about its axis.
double outside_distance(const Track& t, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = t.box.R_world_object.transpose() * (p - t.box.centre);
  const Eigen::Vector3d& h = t.box.half_extents;
  if (t.shape == ObjectShape::cylinder) {
    const double radial = q.head<2>().norm() - h.x(), axial = std::abs(q.z()) - h.z();
    if (radial <= 0.0 && axial <= 0.0) return std::max(radial, axial);
    return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
  }
  const Eigen::Vector3d d = q.cwiseAbs() - h;
  const Eigen::Vector3d out = d.cwiseMax(0.0);
  return out.squaredNorm() > 0.0 ? out.norm() : d.maxCoeff();
}

eval::ObjectSolid solid_of(const Track& t) {
  eval::ObjectSolid s;
  s.name = t.class_name + "_" + std::to_string(t.id);
  s.class_name = t.class_name;
  s.shape = t.shape == ObjectShape::cylinder ? ObjectShape::cylinder : ObjectShape::cuboid;
  s.centre = t.box.centre;
  s.R_world_object = t.box.R_world_object;
  s.half_extents = t.box.half_extents;
  return s;
}
}  // namespace

struct ObjectMapper::Impl {
  objects::ShapeTable shapes;
  ObjectMapperOptions options;
  TablePlane table;
  std::vector<Track> tracks;
  BorderLeads leads;  // cut-off detections that started no object (mapping/border_leads.hpp)
  std::vector<MovedObjectAlignment> alignments;
  int next_id = 1;
  uint64_t keyframe_count = 0;

  void add_points(Track& t, const std::vector<Eigen::Vector3d>& pts) const { t.voxels.add(pts); }

  // The mapped object of `class_name` (any class when null) inside whose solid (grown by
  // owner_margin_m) lie more than half of `pts`; -1 when none.
  int owner_of(const std::vector<Eigen::Vector3d>& pts, const std::string* class_name) const {
    if (pts.empty()) return -1;
    for (size_t i = 0; i < tracks.size(); ++i) {
      const Track& o = tracks[i];
      if ((class_name && o.class_name != *class_name) || !o.box_valid || o.moved || o.inside_of >= 0) continue;
      size_t inside = 0;
      for (const auto& p : pts) inside += outside_distance(o, p) <= options.owner_margin_m;
      if (2 * inside > pts.size()) return static_cast<int>(i);
    }
    return -1;
  }

  // Beyond SPEC 2.2: a detection's points that another mapped object owns — inside its
  // solid grown by owner_margin_m, and not inside the receiving track's own solid — are
  // left to it (touching neighbours share a depth region when a box has no mask).
  std::vector<Eigen::Vector3d> without_others_points(const Track* own, const std::vector<Eigen::Vector3d>& pts) const {
    if (!(options.owner_margin_m >= 0.0)) return pts;
    std::vector<const Track*> others;
    for (const Track& o : tracks)
      if (&o != own && o.box_valid && !o.moved && o.inside_of < 0 && o.observations.size() >= 2) others.push_back(&o);
    if (others.empty()) return pts;
    std::vector<Eigen::Vector3d> kept;
    kept.reserve(pts.size());
    for (const auto& p : pts) {
      const double own_d = own && own->box_valid ? outside_distance(*own, p) : std::numeric_limits<double>::infinity();
      bool taken = false;
      for (const Track* o : others) {
        const double d = outside_distance(*o, p);
        if (d <= options.owner_margin_m && d < own_d) {
          taken = true;
          break;
        }
      }
      if (!taken) kept.push_back(p);
    }
    return kept;
  }

  // The track rigidly moved by T (world): points re-voxelised, solid and history moved.
  void transform_track(Track& t, const Isometry3& T) const {
    std::vector<Eigen::Vector3d> pts;
    pts.reserve(t.points().size());
    for (const auto& p : t.points()) pts.push_back(T * p);
    t.voxels = ObjectVoxels(options.voxel_m, options.max_object_points, options.seed);
    t.voxels.add(pts);
    t.isolation.reset();
    t.circles = {};
    for (auto& c : t.centroid_history) c = T * c;
    t.box.centre = T * t.box.centre;
    t.box.R_world_object = T.linear() * t.box.R_world_object;
  }

  // The first view of a moved object: its points aligned to what the view saw.
  void align_moved(Track& t, const std::vector<Eigen::Vector3d>& seen) {
    const OnTableAlignment a = align_on_table(seen, t.points(), table.normal);
    MovedObjectAlignment rec;
    rec.id = t.id;
    rec.ok = a.ok;
    rec.why = a.why;
    rec.shift_m = a.shift_m;
    rec.turn_rad = a.turn_rad;
    rec.pairs = a.pairs;
    alignments.push_back(rec);
    t.moved = false;
    if (a.ok) transform_track(t, a.T_model_source.inverse());
  }

  // Objects stand on the table: the box's bottom face on the plane, its top kept (a box
  // lifted off it is extended, one that sinks through it — the optimisation can trade
  // height for centre when few points bound the bottom, as on a flat book seen from
  // above — is cut at it).
  void extend_to_table(OrientedBox& b) const { objects::stand_on_table(&b, table.normal, table.d); }

  // The initial solid of a track from its (filtered) points: the shape from the table
  // (or the geometric choice), then the upright cylinder, or the line-aligned cuboid
  // resting on the table with slice refinement. nullopt when the points do not give one.
  std::optional<OrientedBox> initial_solid(Track& t, const std::vector<Eigen::Vector3d>& pts) const {
    if (static_cast<int>(pts.size()) < std::min(options.min_points, 10)) return std::nullopt;
    if (t.shape == ObjectShape::unknown || t.shape_stale || (options.shape_from_evidence && t.keyframes.size() >= 2)) {
      t.shape_stale = false;
      t.shape = options.shape_from_evidence
                    ? objects::resolve_shape_with_evidence(shapes, t.class_name, pts, table.normal)
                    : objects::resolve_shape(shapes, t.class_name, pts, table.normal);
    }
    if (t.shape == ObjectShape::unknown) t.shape = ObjectShape::cuboid;
    if (t.shape == ObjectShape::cylinder) {
      const Eigen::Hyperplane<double, 3> plane(table.normal, table.d);
      const objects::CylinderFit c = objects::fit_upright_cylinder(pts, &plane, options.cylinder_top, options.cylinder_wall_circle,
                                                                   options.cylinder_taper, &t.circles);
      if (c.status != objects::Status::ok || !(c.radius > 0.0) || !(c.half_height > 0.0)) return std::nullopt;
      OrientedBox b;
      b.centre = c.centre;
      b.R_world_object = objects::table_aligned_rotation(table.normal, 0.0);
      b.half_extents = {c.radius, c.radius, c.half_height};
      return b;
    }
    const objects::InitialCuboid init = objects::initial_cuboid(pts, table.normal, t.line_views);
    if (init.status != objects::Status::ok) return std::nullopt;
    OrientedBox b = init.box;
    extend_to_table(b);
    if (options.slice_refinement) {
      std::vector<Eigen::Vector3d> local;
      local.reserve(pts.size());
      for (const auto& p : pts) local.push_back(b.R_world_object.transpose() * (p - b.centre));
      const objects::SliceRefinementResult r = objects::refine_by_slice_sparsity(local, b.half_extents);
      if (r.status == objects::Status::ok && r.half_extents.minCoeff() > 0.0) {
        b.centre += b.R_world_object * r.centre;
        b.half_extents = r.half_extents;
      }
    }
    return b;
  }

  // Issue 18: the optimisation starts from the object's last optimised cuboid, with at most
  // kWarmIterations iterations, when the new initial cuboid lies within kWarm* of the last
  // one (one more view of an object already well seen: its optimum moved little); the
  // iterations it leaves continue at the next refit.
  static constexpr double kWarmCentre_m = 0.005, kWarmExtent_m = 0.005, kWarmYaw_rad = 0.035;
  static constexpr int kWarmIterations = 5;
  bool warm_start(const Track& t, const OrientedBox& initial, ObjectShape previous_shape) const {
    if (!t.box_valid || !t.box_optimised || !t.last_initial || previous_shape != ObjectShape::cuboid) return false;
    const OrientedBox& last = *t.last_initial;
    if ((initial.centre - last.centre).norm() > kWarmCentre_m) return false;
    if ((initial.half_extents - last.half_extents).cwiseAbs().maxCoeff() > kWarmExtent_m) return false;
    const Eigen::Matrix3d dR = last.R_world_object.transpose() * initial.R_world_object;
    return Eigen::AngleAxisd(dR).angle() <= kWarmYaw_rad;
  }

  // The joint optimisation of a cuboid (SPEC 2.6) from `start` (the initial cuboid, or the
  // last optimised one when warm); the box unchanged when it fails.
  OrientedBox optimised_cuboid(const Track& t, const OrientedBox& b, const std::vector<Eigen::Vector3d>& pts,
                               int max_iterations) const {
    if (!options.optimise || t.observations.empty()) return b;
    std::vector<double> line_yaws;
    for (const auto& v : t.line_views) {
      const auto y = objects::supporting_line_yaws(b, v);
      line_yaws.insert(line_yaws.end(), y.begin(), y.end());
    }
    objects::OptimiseObjectOptions oo;
    oo.seed = objects::isolation_seed(options.seed + 1, static_cast<uint64_t>(t.id));
    if (max_iterations > 0) oo.max_iterations = max_iterations;
    const objects::OptimiseObjectResult r = objects::optimise_object(b, t.observations, pts, line_yaws, table.normal, oo);
    const bool ok = r.status == objects::Status::ok && r.box.half_extents.allFinite() &&
                    r.box.half_extents.minCoeff() > 0.0 && r.box.centre.allFinite();
    return ok ? r.box : b;
  }

  // Beyond SPEC 2.6: a refit replaces the solid only when it explains the object's stored
  // detections (objects/observation_consistency.hpp) at least as well, up to the tolerance.
  // A solid of the shape a new class gave (class_votes) is not held to the old one's.
  bool keeps_consistent(Track& t, const OrientedBox& candidate, ObjectShape previous_shape, bool reshaped) const {
    if (!options.consistent_refits || !t.box_valid || static_cast<int>(t.observations.size()) < 3) return true;
    if (reshaped && t.shape != previous_shape) return true;
    const double now = objects::observation_consistency(t.box, t.observations);
    const double next = objects::observation_consistency(candidate, t.observations);
    if (next >= now - options.consistency_tolerance) return true;
    t.shape = previous_shape;  // the solid kept is of its shape
    return false;
  }

  void refit(Track& t, StageTimes* times = nullptr) {
    const ObjectShape previous_shape = t.shape;
    const bool reshaped = t.shape_stale;
    StageTimes local;
    StageTimes& st = times ? *times : local;
    auto tic = Clock::now();
    std::vector<Eigen::Vector3d> pts;
    if (options.isolation_forest && static_cast<int>(t.points().size()) >= 30) {
      objects::IsolationForestOptions io;
      io.seed = objects::isolation_seed(options.seed, static_cast<uint64_t>(t.id));
      if (options.incremental_isolation) {
        IncrementalIsolationOptions ii;
        ii.forest = io;
        pts = t.isolation.inliers(t.points(), ii);
      } else {
        pts = objects::remove_isolation_outliers(t.points(), io);
      }
    } else {
      pts = t.points();
    }
    st.isolation_ms += ms_since(tic);
    tic = Clock::now();
    const std::optional<OrientedBox> initial = initial_solid(t, pts);
    st.initial_pose_ms += ms_since(tic);
    if (!initial) {
      if (t.box_valid) t.shape = previous_shape;  // the solid kept is of its shape
      return;
    }
    if (t.shape == ObjectShape::cylinder) {
      if (!keeps_consistent(t, *initial, previous_shape, reshaped)) return;
      t.box = *initial;
      t.box_valid = true;
      t.box_optimised = false;
      return;
    }
    tic = Clock::now();
    const bool warm = warm_start(t, *initial, previous_shape);
    t.last_initial = *initial;
    OrientedBox b = warm ? optimised_cuboid(t, t.box, pts, kWarmIterations) : optimised_cuboid(t, *initial, pts, 0);
    st.optimise_ms += ms_since(tic);
    // Beyond SPEC 2.6: the optimisation may not give up the object's own points. Its box
    // terms follow the detection boxes; boxes a few pixels off each (a real detector's)
    // can pull a cuboid smaller view after view, leaving points outside that the initial
    // cuboid held: then the initial cuboid stays.
    if (options.keep_points_inside >= 0.0 &&
        objects::fraction_inside(b, pts, kInsideMargin_m) <
            objects::fraction_inside(*initial, pts, kInsideMargin_m) - options.keep_points_inside)
      b = *initial;
    // The refinement and the optimisation may lift the bottom face off the table (no
    // points within 1 cm of it survive the background filter): objects stand on it.
    extend_to_table(b);
    if (options.robust_cuboid_faces) b = objects::robust_cuboid_faces(b, pts).box;
    if (b.half_extents.minCoeff() > 0.0 && b.centre.allFinite() && keeps_consistent(t, b, previous_shape, reshaped)) {
      t.box = b;
      t.box_valid = true;
      t.box_optimised = options.optimise;
    }
  }

  bool associates(const Track& t, const ImageBox& det_box, const std::vector<Eigen::Vector3d>& pts,
                  const Isometry3& T_wc, const PinholeCamera& K, double* iou) const {
    if (!t.box_valid) return false;
    const auto projected = objects::project_box_corners(t.box, T_wc, K);
    const objects::ProjectedIouResult p = objects::projected_iou_test(projected, det_box, options.min_projected_iou);
    *iou = p.iou;
    if (!p.pass) return false;
    // A moved object's point statistics describe views of its old place: where the robot
    // put it (the projected IoU) is the evidence until a view has aligned it.
    if (t.moved) return true;
    const bool previous = t.last_keyframe + 1 == keyframe_count;
    const auto b1 = previous ? t.box_t1 : std::nullopt;
    const auto b2 = previous ? t.box_t2 : std::nullopt;
    if (objects::motion_iou_test(det_box, b1, b2).pass) return true;
    objects::MannWhitneyOptions mw;
    mw.seed = objects::isolation_seed(options.seed + 2, static_cast<uint64_t>(t.id));
    if (objects::mann_whitney_test(pts, t.points(), mw).pass) return true;
    return objects::centroid_t_test(mean_of(pts), t.centroid_history).pass;
  }

  // class_votes: the track takes the class most of its detections gave (ties keep the
  // current one); a new class resolves its shape again at the refit.
  void vote_class(Track& t, std::vector<std::string>* notes) const {
    const std::string* top = &t.class_name;
    int most = 0;
    if (const auto it = t.class_votes.find(t.class_name); it != t.class_votes.end()) most = it->second;
    for (const auto& [cls, n] : t.class_votes)
      if (n > most) {
        most = n;
        top = &cls;
      }
    if (*top == t.class_name) return;
    if (notes) notes->push_back(t.class_name + "_" + std::to_string(t.id) + " is a " + *top + " (" + std::to_string(most) +
                                " of " + std::to_string(t.centroid_history.size()) + " detections)");
    t.class_name = *top;
    t.shape_stale = true;
  }

  int merge_duplicates(std::vector<std::string>* notes) {
    int merged = 0;
    for (size_t i = 0; i < tracks.size(); ++i) {
      for (size_t j = i + 1; j < tracks.size();) {
        Track& a = tracks[i];
        Track& b = tracks[j];
        if (a.inside_of == b.id || b.inside_of == a.id) {  // one was put inside the other
          ++j;
          continue;
        }
        bool co_visible = false;
        for (uint64_t k : b.keyframes)
          if (a.keyframes.count(k)) co_visible = true;
        bool same = false;
        bool confused = false;
        if (a.class_name == b.class_name && !co_visible && a.box_valid && b.box_valid) {
          // Beyond SPEC 2.2, as for the class confusion below: a part of an object mapped on
          // its own (a fragment from views that saw only that part) lies mostly inside it.
          const eval::ObjectSolid sa = solid_of(a), sb = solid_of(b);
          const double smaller = std::min(sa.volume(), sb.volume());
          same = eval::iou_3d(sa, sb) >= 0.3 || objects::welch_t_test(a.points(), b.points()).pass ||
                 (smaller > 0.0 && eval::intersection_volume(sa, sb) >= options.confusion_overlap * smaller);
        } else if (a.class_name != b.class_name && a.box_valid && b.box_valid) {
          // Beyond SPEC 2.2: a detector that confuses classes now and then makes a second
          // object of another class in the same place. Two solid objects cannot share
          // space, so when most of the smaller one lies inside the other they are one:
          // the class seen more often wins (the older object on a tie).
          const eval::ObjectSolid sa = solid_of(a), sb = solid_of(b);
          const double smaller = std::min(sa.volume(), sb.volume());
          confused = smaller > 0.0 && eval::intersection_volume(sa, sb) >= options.confusion_overlap * smaller;
          same = confused;
        }
        if (!same) {
          ++j;
          continue;
        }
        notes->push_back("merged " + b.class_name + "_" + std::to_string(b.id) + " into " + a.class_name + "_" +
                         std::to_string(a.id) + (confused ? " (class confusion)" : " (duplicate)"));
        if (options.class_votes) {
          for (const auto& [cls, n] : b.class_votes) a.class_votes[cls] += n;
          const std::string before = a.class_name;
          vote_class(a, notes);
          if (a.class_name != before && a.class_name == b.class_name && b.shape != ObjectShape::unknown) {
            a.shape = b.shape;
            a.shape_stale = false;
          }
        } else if (confused && b.centroid_history.size() > a.centroid_history.size()) {
          a.class_name = b.class_name;
          a.shape = b.shape;
        }
        a.voxels.add(b.voxels);
        a.isolation.reset();
        a.circles = {};
        a.centroid_history.insert(a.centroid_history.end(), b.centroid_history.begin(), b.centroid_history.end());
        a.observations.insert(a.observations.end(), b.observations.begin(), b.observations.end());
        a.line_views.insert(a.line_views.end(), b.line_views.begin(), b.line_views.end());
        a.keyframes.insert(b.keyframes.begin(), b.keyframes.end());
        tracks.erase(tracks.begin() + static_cast<std::ptrdiff_t>(j));
        refit(tracks[i]);
        ++merged;
      }
    }
    return merged;
  }
};

ObjectMapper::ObjectMapper(objects::ShapeTable shapes, ObjectMapperOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->shapes = std::move(shapes);
  impl_->options = options;
}
ObjectMapper::~ObjectMapper() = default;
ObjectMapper::ObjectMapper(ObjectMapper&&) noexcept = default;
ObjectMapper& ObjectMapper::operator=(ObjectMapper&&) noexcept = default;

void ObjectMapper::set_table_plane(const TablePlane& plane) { impl_->table = plane; }
const TablePlane& ObjectMapper::table_plane() const { return impl_->table; }
size_t ObjectMapper::object_count() const { return impl_->tracks.size(); }

MapperFrameReport ObjectMapper::add_keyframe(const RgbdFrame& frame, const Isometry3& T_wc,
                                             const std::vector<LineSegment2>& lines) {
  Impl& s = *impl_;
  MapperFrameReport rep;
  const uint64_t kf = s.keyframe_count;
  rep.detections = static_cast<int>(frame.detections.size());
  std::vector<size_t> seen;
  std::vector<char> used(s.tracks.size(), 0);
  const auto t_association = Clock::now();
  const std::vector<LineSegment2> object_lines = lines_off_the_table(lines, frame, T_wc, s.table);
  for (const Detection& det : frame.detections) {
    const ImageBox box = ImageBox::from_detection(det);
    if (!box.valid() || box.area() <= 0.0) {
      ++rep.skipped;
      rep.notes.push_back(det.class_name + ": invalid box");
      continue;
    }
    if (det.score < s.options.min_score) {
      ++rep.skipped;
      continue;
    }
    const DetectionPoints dp = detection_points(frame, T_wc, det, s.table);
    if (static_cast<int>(dp.points_world.size()) < s.options.min_points) {
      ++rep.skipped;
      rep.notes.push_back(det.class_name + ": " + (dp.why_empty.empty() ? "too few points" : dp.why_empty));
      continue;
    }
    int best = -1;
    double best_iou = 0.0;
    for (size_t i = 0; i < s.tracks.size(); ++i) {
      if (used[i] || s.tracks[i].class_name != det.class_name || s.tracks[i].inside_of >= 0) continue;
      double iou = 0.0;
      if (s.associates(s.tracks[i], box, dp.points_world, T_wc, frame.K, &iou) && iou > best_iou) {
        best = static_cast<int>(i);
        best_iou = iou;
      }
    }
    // Beyond SPEC 2.2: a detection whose points lie mostly inside one mapped object of its
    // class is that object, whatever the association statistics said.
    if (best < 0 && s.options.owner_margin_m >= 0.0) {
      const int owner = s.owner_of(dp.points_world, &det.class_name);
      if (owner >= 0 && !used[static_cast<size_t>(owner)]) best = owner;
    }
    // Beyond SPEC 2.2 (class_votes): a detection of another class lying mostly inside one
    // mapped object is that object too; its class is one vote (vote_class below).
    if (best < 0 && s.options.class_votes && s.options.owner_margin_m >= 0.0) {
      const int owner = s.owner_of(dp.points_world, nullptr);
      if (owner >= 0 && !used[static_cast<size_t>(owner)]) best = owner;
    }
    const double W = frame.K.width, H = frame.K.height, m = s.options.border_px;
    if (best < 0) {
      if (det.x1 < m || det.y1 < m || det.x2 > W - 1 - m || det.y2 > H - 1 - m) {
        ++rep.skipped;
        rep.notes.push_back(det.class_name + ": new object too close to the image border");
        s.leads.add(det.class_name, dp.points_world);
        continue;
      }
      std::vector<Eigen::Vector3d> own = s.without_others_points(nullptr, dp.points_world);
      if (static_cast<int>(own.size()) < s.options.min_points) {
        ++rep.skipped;
        rep.notes.push_back(det.class_name + ": its points belong to mapped objects");
        continue;
      }
      Track t;
      t.id = s.next_id++;
      t.class_name = det.class_name;
      t.voxels = ObjectVoxels(s.options.voxel_m, s.options.max_object_points, s.options.seed);
      s.add_points(t, own);
      s.tracks.push_back(std::move(t));
      used.push_back(0);
      best = static_cast<int>(s.tracks.size()) - 1;
      ++rep.created;
    } else {
      Track& t = s.tracks[static_cast<size_t>(best)];
      if (t.moved) s.align_moved(t, dp.points_world);
      const double r_max = t.box.half_extents.norm() * (t.observations.size() >= 5 ? 0.9 : 1.0);
      const Eigen::Vector3d c = t.box.centre;
      std::vector<Eigen::Vector3d> near;
      for (const auto& p : dp.points_world)
        if ((p - c).norm() <= r_max) near.push_back(p);
      s.add_points(t, s.without_others_points(&t, near));
      ++rep.associated;
    }
    used[static_cast<size_t>(best)] = 1;
    Track& t = s.tracks[static_cast<size_t>(best)];
    ++t.class_votes[det.class_name];
    t.centroid_history.push_back(mean_of(dp.points_world));
    objects::ObjectObservation ob{T_wc, frame.K, box};
    if (s.options.occlusion_aware_boxes) {
      const Isometry3 T_cw = T_wc.inverse();
      std::vector<double> z;
      z.reserve(dp.points_world.size());
      for (const auto& p : dp.points_world) z.push_back((T_cw * p).z());
      ob.occluded = occluded_box_sides(frame.depth, box, std::move(z));
    }
    t.observations.push_back(ob);
    t.line_views.push_back({T_wc, frame.K, box, objects::select_object_lines(object_lines, box)});
    if (static_cast<int>(t.line_views.size()) > s.options.max_line_views) t.line_views.erase(t.line_views.begin());
    if (static_cast<int>(t.observations.size()) > 3 * s.options.max_line_views)
      t.observations.erase(t.observations.begin());
    t.box_t2 = (t.last_keyframe + 1 == kf) ? t.box_t1 : std::nullopt;
    t.box_t1 = box;
    t.last_keyframe = kf;
    t.keyframes.insert(kf);
    seen.push_back(static_cast<size_t>(best));
  }
  rep.association_ms = ms_since(t_association);
  StageTimes times;
  for (size_t i : seen) {
    if (s.options.class_votes) s.vote_class(s.tracks[i], &rep.notes);
    s.refit(s.tracks[i], &times);
    rep.object_points = std::max(rep.object_points, static_cast<int>(s.tracks[i].voxels.size()));
  }
  rep.isolation_ms = times.isolation_ms;
  rep.initial_pose_ms = times.initial_pose_ms;
  rep.optimise_ms = times.optimise_ms;
  const auto t_merge = Clock::now();
  rep.merged = s.merge_duplicates(&rep.notes);
  rep.merge_ms = ms_since(t_merge);
  ++s.keyframe_count;
  return rep;
}

bool ObjectMapper::move_object(int id, const Isometry3& T_new_old) {
  for (Track& t : impl_->tracks) {
    if (t.id != id) continue;
    impl_->transform_track(t, T_new_old);
    t.observations.clear();
    t.line_views.clear();
    t.keyframes.clear();
    t.box_t1.reset();
    t.box_t2.reset();
    t.moved = true;
    return true;
  }
  return false;
}

bool ObjectMapper::set_inside(int id, int container_id) {
  Track* inner = nullptr;
  bool container = false;
  for (Track& t : impl_->tracks) {
    if (t.id == id) inner = &t;
    if (t.id == container_id) container = true;
  }
  if (!inner || !container || id == container_id) return false;
  inner->inside_of = container_id;
  return true;
}

bool ObjectMapper::remove_object(int id) {
  auto& tr = impl_->tracks;
  const auto it = std::find_if(tr.begin(), tr.end(), [id](const Track& t) { return t.id == id; });
  if (it == tr.end()) return false;
  tr.erase(it);
  return true;
}

const std::vector<ObjectMapper::MovedObjectAlignment>& ObjectMapper::moved_alignments() const {
  return impl_->alignments;
}

std::vector<BorderLead> ObjectMapper::border_leads() const { return impl_->leads.open(map()); }

ObjectMap ObjectMapper::map() const {
  ObjectMap m;
  m.table = impl_->table;
  for (const Track& t : impl_->tracks) {
    if (!t.box_valid) continue;
    MapObject o;
    o.id = t.id;
    o.class_name = t.class_name;
    o.shape = t.shape == ObjectShape::cylinder ? ObjectShape::cylinder : ObjectShape::cuboid;
    o.centre = t.box.centre;
    o.rpy = rpy_from_rotation(t.box.R_world_object);
    o.half_extents = t.box.half_extents;
    if (o.shape == ObjectShape::cylinder) o.half_extents.y() = o.half_extents.x();
    o.observations = static_cast<int>(t.centroid_history.size());
    if (const auto it = t.class_votes.find(t.class_name); it != t.class_votes.end()) o.class_votes = it->second;
    if (valid_object(o)) m.objects.push_back(o);
  }
  return m;
}

std::vector<eval::ObjectSolid> ObjectMapper::solids() const {
  std::vector<eval::ObjectSolid> out;
  for (const Track& t : impl_->tracks)
    if (t.box_valid) out.push_back(solid_of(t));
  return out;
}

}  // namespace activemap::slam
