// The object mapper end to end on ray-cast frames of boxes and an upright cylinder
// standing on the table z = 0, whose true solids are known; and on bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "activemap/slam/eval/iou_solid.hpp"
#include "activemap/slam/mapping/object_mapper.hpp"
#include "activemap/slam/mapping/object_lines.hpp"

using namespace activemap::slam;

namespace {
struct TrueSolid {
  std::string class_name;
  ObjectShape shape;
  Eigen::Vector3d centre;       // m
  Eigen::Vector3d half_extents; // m (cylinder: radius, radius, half height)
};

// Distance along the ray (o + t d) to an axis-aligned box, or +inf.
double hit_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const TrueSolid& s) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double lo = s.centre[k] - s.half_extents[k], hi = s.centre[k] + s.half_extents[k];
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < lo || o[k] > hi) return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (lo - o[k]) / d[k], b = (hi - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

// Distance to an upright closed cylinder, or +inf.
double hit_cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const TrueSolid& s) {
  const double r = s.half_extents.x(), zlo = s.centre.z() - s.half_extents.z(), zhi = s.centre.z() + s.half_extents.z();
  double best = std::numeric_limits<double>::infinity();
  if (std::abs(d.z()) > 1e-12) {  // the top cap
    const double t = (zhi - o.z()) / d.z();
    const Eigen::Vector3d p = o + t * d;
    if (t > 0 && (p.head<2>() - s.centre.head<2>()).norm() <= r) best = t;
  }
  const Eigen::Vector2d oc = o.head<2>() - s.centre.head<2>(), dd = d.head<2>();
  const double a = dd.squaredNorm(), b = 2 * oc.dot(dd), c = oc.squaredNorm() - r * r;
  const double disc = b * b - 4 * a * c;
  if (a > 1e-12 && disc >= 0) {
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    const double z = o.z() + t * d.z();
    if (t > 0 && z >= zlo && z <= zhi) best = std::min(best, t);
  }
  return best;
}

// A depth frame of the solids on the table z = 0 from a camera at `eye` looking at
// `target`; one detection per visible solid (the bounding box of its pixels, grown by 2 px).
RgbdFrame render(const std::vector<TrueSolid>& solids, const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                 Isometry3* T_wc, uint64_t index) {
  RgbdFrame f;
  f.index = index;
  f.timestamp = static_cast<double>(index);
  f.K = PinholeCamera{};
  f.bgr = cv::Mat(f.K.height, f.K.width, CV_8UC3, cv::Scalar(128, 128, 128));
  f.depth = cv::Mat(f.K.height, f.K.width, CV_32FC1, cv::Scalar(0.0f));
  camera_look_at(eye, target, T_wc);
  std::vector<int> counts(solids.size(), 0);
  std::vector<int> x1(solids.size(), 1 << 30), y1(solids.size(), 1 << 30), x2(solids.size(), -1), y2(solids.size(), -1);
  for (int v = 0; v < f.K.height; ++v)
    for (int u = 0; u < f.K.width; ++u) {
      const Eigen::Vector3d ray_c = f.K.backproject(u, v, 1.0);  // z = 1
      const Eigen::Vector3d d = T_wc->linear() * ray_c;
      const Eigen::Vector3d o = T_wc->translation();
      double best = d.z() < 0 ? -o.z() / d.z() : std::numeric_limits<double>::infinity();  // the table
      int who = -1;
      for (size_t i = 0; i < solids.size(); ++i) {
        const double t = solids[i].shape == ObjectShape::cylinder ? hit_cylinder(o, d, solids[i]) : hit_box(o, d, solids[i]);
        if (t < best) {
          best = t;
          who = static_cast<int>(i);
        }
      }
      if (!std::isfinite(best)) continue;
      f.depth.at<float>(v, u) = static_cast<float>(best);  // ray_c has z = 1: t is the depth
      if (who >= 0) {
        ++counts[static_cast<size_t>(who)];
        x1[static_cast<size_t>(who)] = std::min(x1[static_cast<size_t>(who)], u);
        y1[static_cast<size_t>(who)] = std::min(y1[static_cast<size_t>(who)], v);
        x2[static_cast<size_t>(who)] = std::max(x2[static_cast<size_t>(who)], u);
        y2[static_cast<size_t>(who)] = std::max(y2[static_cast<size_t>(who)], v);
      }
    }
  for (size_t i = 0; i < solids.size(); ++i) {
    if (counts[i] < 50) continue;
    Detection det;
    det.class_name = solids[i].class_name;
    det.score = 0.9;
    det.x1 = std::max(0, x1[i] - 2);
    det.y1 = std::max(0, y1[i] - 2);
    det.x2 = std::min(f.K.width - 1, x2[i] + 2);
    det.y2 = std::min(f.K.height - 1, y2[i] + 2);
    f.detections.push_back(det);
  }
  return f;
}

objects::ShapeTable shapes() {
  std::string error;
  auto t = objects::ShapeTable::parse("classes:\n  box: cuboid\n  block: cuboid\n  cup: cylinder\n", "test", &error);
  EXPECT_TRUE(t) << error;
  return *t;
}

eval::ObjectSolid solid_of(const TrueSolid& t) {
  eval::ObjectSolid s;
  s.name = t.class_name;
  s.class_name = t.class_name;
  s.shape = t.shape;
  s.centre = t.centre;
  s.R_world_object = Eigen::Matrix3d::Identity();
  s.half_extents = t.half_extents;
  return s;
}

eval::ObjectSolid solid_of(const MapObject& o) {
  eval::ObjectSolid s;
  s.name = o.class_name;
  s.class_name = o.class_name;
  s.shape = o.shape;
  s.centre = o.centre;
  s.R_world_object = rotation_from_rpy(o.rpy.x(), o.rpy.y(), o.rpy.z());
  s.half_extents = o.half_extents;
  return s;
}

const std::vector<Eigen::Vector3d> kEyes = {{0.25, -0.15, 0.5}, {0.25, 0.15, 0.5}, {0.15, 0.0, 0.45}};
const Eigen::Vector3d kTarget(0.45, 0.0, 0.0);

std::vector<TrueSolid> desk() {
  return {{"box", ObjectShape::cuboid, {0.45, -0.08, 0.06}, {0.05, 0.035, 0.06}},
          {"cup", ObjectShape::cylinder, {0.47, 0.09, 0.05}, {0.04, 0.04, 0.05}}};
}

// The desk's box and cup mapped from the three views.
ObjectMapper mapped_desk() {
  ObjectMapper mapper(shapes());
  mapper.set_table_plane(TablePlane{});
  for (size_t k = 0; k < kEyes.size(); ++k) {
    Isometry3 T;
    mapper.add_keyframe(render(desk(), kEyes[k], kTarget, &T, k), T, {});
  }
  return mapper;
}

const MapObject* find(const ObjectMap& m, const std::string& cls) {
  for (const auto& o : m.objects)
    if (o.class_name == cls) return &o;
  return nullptr;
}
}  // namespace

TEST(ObjectMapper, BoxAndCupFromThreeViewsMatchTheirTrueSolids) {
  ObjectMapper mapper(shapes());
  mapper.set_table_plane(TablePlane{});
  const auto solids = desk();
  for (size_t k = 0; k < kEyes.size(); ++k) {
    Isometry3 T;
    const RgbdFrame f = render(solids, kEyes[k], kTarget, &T, k);
    ASSERT_EQ(f.detections.size(), 2u);
    const auto rep = mapper.add_keyframe(f, T, {});
    std::string notes;
    for (const auto& n : rep.notes) notes += n + "; ";
    EXPECT_EQ(rep.skipped, 0) << "view " << k << ": " << notes;
  }
  const ObjectMap m = mapper.map();
  ASSERT_EQ(m.objects.size(), 2u);
  for (const auto& t : solids) {
    const MapObject* o = find(m, t.class_name);
    ASSERT_NE(o, nullptr) << t.class_name;
    EXPECT_EQ(o->shape, t.shape);
    EXPECT_LT((o->centre - t.centre).norm(), 0.01) << t.class_name;
    EXPECT_GT(eval::iou_3d(solid_of(*o), solid_of(t)), 0.7) << t.class_name;
    EXPECT_NEAR(o->centre.z() - o->half_extents.z(), 0.0, 0.003) << "stands on the table";
  }
}

TEST(ObjectMapper, ClassConfusionIsMergedIntoTheClassSeenMoreOften) {
  ObjectMapper mapper(shapes());
  mapper.set_table_plane(TablePlane{});
  const std::vector<TrueSolid> solids = {{"box", ObjectShape::cuboid, {0.45, 0.0, 0.05}, {0.05, 0.05, 0.05}}};
  for (size_t k = 0; k < kEyes.size(); ++k) {
    Isometry3 T;
    RgbdFrame f = render(solids, kEyes[k], kTarget, &T, k);
    ASSERT_EQ(f.detections.size(), 1u);
    if (k == 1) f.detections[0].class_name = "block";  // the detector confuses it once
    mapper.add_keyframe(f, T, {});
  }
  const ObjectMap m = mapper.map();
  ASSERT_EQ(m.objects.size(), 1u);
  EXPECT_EQ(m.objects[0].class_name, "box");
}

// The detector calls a cup a box in the first view and a cup in the next two (beyond SPEC
// 2.2, class_votes): the later detections lie inside the object mapped from the first, so
// they are it; the class most detections gave wins, and the shape follows the class. Without
// the votes the first class stays.
TEST(ObjectMapper, TheClassMostDetectionsGiveWinsAndTheShapeFollows) {
  const std::vector<TrueSolid> solids = {{"cup", ObjectShape::cylinder, {0.45, 0.0, 0.05}, {0.04, 0.04, 0.05}}};
  for (const bool votes : {true, false}) {
    ObjectMapperOptions options;
    options.class_votes = votes;
    ObjectMapper mapper(shapes(), options);
    mapper.set_table_plane(TablePlane{});
    int created = 0;
    for (size_t k = 0; k < kEyes.size(); ++k) {
      Isometry3 T;
      RgbdFrame f = render(solids, kEyes[k], kTarget, &T, k);
      ASSERT_EQ(f.detections.size(), 1u);
      if (k == 0) f.detections[0].class_name = "box";
      created += mapper.add_keyframe(f, T, {}).created;
    }
    const ObjectMap m = mapper.map();
    ASSERT_EQ(m.objects.size(), 1u) << "votes " << votes;
    const MapObject& o = m.objects[0];
    if (!votes) {
      EXPECT_EQ(o.class_name, "box") << "without votes the first class stays";
      continue;
    }
    EXPECT_EQ(created, 1);
    EXPECT_EQ(o.class_name, "cup");
    EXPECT_EQ(o.shape, ObjectShape::cylinder);
    EXPECT_EQ(o.observations, 3);
    EXPECT_EQ(o.class_votes, 2);
    EXPECT_GT(eval::iou_3d(solid_of(o), solid_of(solids[0])), 0.7);
  }
}

// A view whose detection covers only one end of a flat book-like box (the rest hidden)
// overlaps the object's projected box too little to be associated; its points lying inside
// the object mapped so far, they go to it instead of starting a new object (beyond SPEC 2.2).
TEST(ObjectMapper, AFragmentInsideAnObjectOfItsClassIsMerged) {
  ObjectMapper mapper(shapes());
  mapper.set_table_plane(TablePlane{});
  const std::vector<TrueSolid> solids = {{"box", ObjectShape::cuboid, {0.45, 0.0, 0.02}, {0.06, 0.085, 0.02}}};
  int created = 0;
  for (size_t k = 0; k < kEyes.size(); ++k) {
    Isometry3 T;
    RgbdFrame f = render(solids, kEyes[k], kTarget, &T, k);
    ASSERT_EQ(f.detections.size(), 1u);
    if (k == 2) {  // only the far end's last fifth
      Detection& d = f.detections[0];
      d.y2 = d.y1 + 0.2 * (d.y2 - d.y1);
    }
    const auto rep = mapper.add_keyframe(f, T, {});
    created += rep.created;
  }
  EXPECT_EQ(created, 1) << "the cut-off view's points are the mapped box's";
  const ObjectMap m = mapper.map();
  ASSERT_EQ(m.objects.size(), 1u);
  EXPECT_GT(eval::iou_3d(solid_of(m.objects[0]), solid_of(solids[0])), 0.7);
}

TEST(ObjectMapper, UnknownClassGetsAGeometricShape) {
  ObjectMapper mapper(shapes());
  mapper.set_table_plane(TablePlane{});
  auto solids = desk();
  solids[0].class_name = "gizmo";  // not in the table
  solids[1].class_name = "thing";
  for (size_t k = 0; k < kEyes.size(); ++k) {
    Isometry3 T;
    const RgbdFrame f = render(solids, kEyes[k], kTarget, &T, k);
    mapper.add_keyframe(f, T, {});
  }
  const ObjectMap m = mapper.map();
  ASSERT_EQ(m.objects.size(), 2u);
  EXPECT_EQ(find(m, "gizmo")->shape, ObjectShape::cuboid);
  EXPECT_EQ(find(m, "thing")->shape, ObjectShape::cylinder);
}

TEST(ObjectMapper, BadInputIsSkippedWithAReasonAndTheMapStaysValid) {
  ObjectMapper mapper(shapes());
  mapper.set_table_plane(TablePlane{});
  Isometry3 T;
  RgbdFrame f = render(desk(), kEyes[0], kTarget, &T, 0);
  const auto good = f.detections;

  f.detections.clear();  // no detections at all
  auto rep = mapper.add_keyframe(f, T, {});
  EXPECT_EQ(rep.detections, 0);
  EXPECT_EQ(mapper.map().objects.size(), 0u);

  Detection outside = good[0];  // entirely outside the image
  outside.x1 = 700;
  outside.x2 = 800;
  Detection nan_box = good[0];
  nan_box.y2 = std::nan("");
  f.detections = {outside, nan_box};
  rep = mapper.add_keyframe(f, T, {});
  EXPECT_EQ(rep.skipped, 2);
  EXPECT_EQ(rep.notes.size(), 2u);

  RgbdFrame no_depth = f;  // a box with no valid depth
  no_depth.depth = cv::Mat(f.depth.size(), CV_32FC1, cv::Scalar(0.0f));
  no_depth.detections = good;
  rep = mapper.add_keyframe(no_depth, T, {});
  EXPECT_EQ(rep.skipped, 2);
  ASSERT_FALSE(rep.notes.empty());
  EXPECT_EQ(mapper.map().objects.size(), 0u);

  RgbdFrame nans = f;  // NaN and infinite depth sprinkled over the objects
  nans.depth = f.depth.clone();
  for (int v = 0; v < nans.depth.rows; v += 3)
    for (int u = 0; u < nans.depth.cols; u += 5)
      nans.depth.at<float>(v, u) = (u + v) % 2 ? std::nanf("") : std::numeric_limits<float>::infinity();
  nans.detections = good;
  rep = mapper.add_keyframe(nans, T, {});
  EXPECT_EQ(rep.created, 2);
  const ObjectMap m = mapper.map();
  ASSERT_EQ(m.objects.size(), 2u);
  for (const auto& o : m.objects) {
    EXPECT_TRUE(o.centre.allFinite());
    EXPECT_TRUE(o.half_extents.allFinite());
    EXPECT_GT(o.half_extents.minCoeff(), 0.0);
  }
}

TEST(ObjectLines, TableTextureLinesAreDroppedObjectEdgesKept) {
  const std::vector<TrueSolid> solids = {{"box", ObjectShape::cuboid, {0.45, 0.0, 0.05}, {0.05, 0.05, 0.05}}};
  Isometry3 T;
  const RgbdFrame f = render(solids, {0.45, 0.0, 0.5}, {0.45, 0.0, 0.0}, &T, 0);  // straight down
  const Eigen::Vector2d c = *f.K.project(T.inverse() * Eigen::Vector3d(0.45, 0.0, 0.1));  // top centre
  const Eigen::Vector2d far = *f.K.project(T.inverse() * Eigen::Vector3d(0.30, 0.15, 0.0));  // bare table
  LineSegment2 on_top{c - Eigen::Vector2d(30, 0), c + Eigen::Vector2d(30, 0)};
  LineSegment2 on_table{far - Eigen::Vector2d(30, 0), far + Eigen::Vector2d(30, 0)};
  LineSegment2 broken{Eigen::Vector2d(std::nan(""), 0), Eigen::Vector2d(1, 1)};
  const auto kept = lines_off_the_table({on_top, on_table, broken}, f, T, TablePlane{});
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_NEAR(kept[0].a.x(), on_top.a.x(), 1e-9);
  RgbdFrame empty = f;
  empty.depth = cv::Mat();
  EXPECT_TRUE(lines_off_the_table({on_top}, empty, T, TablePlane{}).empty());
}

// A box cut by the image border starts no object (SPEC 2.2) but leaves a border lead at
// its visible part; a view that sees it whole maps it, and the lead is then explained.
TEST(ObjectMapper, ABoxCutByTheBorderLeavesALeadUntilAViewMapsIt) {
  ObjectMapper mapper(shapes());
  mapper.set_table_plane(TablePlane{});
  const std::vector<TrueSolid> solids = {{"box", ObjectShape::cuboid, {0.45, 0.0, 0.05}, {0.05, 0.05, 0.05}}};
  Isometry3 T;
  // Looking down 20 cm to the side from 0.45 m up: the box straddles the image's edge.
  RgbdFrame cut = render(solids, {0.44, 0.20, 0.45}, {0.45, 0.20, 0.0}, &T, 0);
  ASSERT_EQ(cut.detections.size(), 1u);
  const Detection& d = cut.detections[0];
  ASSERT_TRUE(d.x1 <= 10 || d.y1 <= 10 || d.x2 >= cut.K.width - 11 || d.y2 >= cut.K.height - 11);
  const auto rep = mapper.add_keyframe(cut, T, {});
  EXPECT_EQ(rep.created, 0);
  EXPECT_EQ(mapper.object_count(), 0u);
  auto leads = mapper.border_leads();
  ASSERT_EQ(leads.size(), 1u);
  EXPECT_EQ(leads[0].class_name, "box");
  EXPECT_EQ(leads[0].sightings, 1);
  // Its points are the box's visible part: inside the true box (1 cm of slack), above the table.
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(leads[0].min[k], solids[0].centre[k] - solids[0].half_extents[k] - 0.01) << k;
    EXPECT_LE(leads[0].max[k], solids[0].centre[k] + solids[0].half_extents[k] + 0.01) << k;
  }
  // A view that sees the box whole.
  const RgbdFrame whole = render(solids, {0.25, 0.0, 0.5}, {0.45, 0.0, 0.0}, &T, 1);
  mapper.add_keyframe(whole, T, {});
  EXPECT_EQ(mapper.object_count(), 1u);
  EXPECT_TRUE(mapper.border_leads().empty());
}

// Issue 16's living map: the robot moves the box; where it believes it put it is 9 mm off
// where the box really stands (a slip). The first view of the moved box aligns the box's
// points to the view: the map box ends at the true place, and no duplicate appears.
TEST(ObjectMapper, AMovedObjectIsRealignedByTheFirstViewAndNotDuplicated) {
  ObjectMapper mapper = mapped_desk();
  auto solids = desk();
  const ObjectMap before = mapper.map();
  const MapObject* box = find(before, "box");
  ASSERT_NE(box, nullptr);
  const int box_id = box->id;
  const Eigen::Vector2d error_before = box->centre.head<2>() - solids[0].centre.head<2>();
  const Eigen::Vector3d believed_shift(0.0, -0.10, 0.0), slip(0.008, -0.005, 0.0);
  Isometry3 T_new_old = Isometry3::Identity();
  T_new_old.translation() = believed_shift;
  ASSERT_TRUE(mapper.move_object(box_id, T_new_old));
  EXPECT_FALSE(mapper.move_object(12345, T_new_old));
  {
    const ObjectMap now = mapper.map();
    const MapObject* moved = find(now, "box");
    ASSERT_NE(moved, nullptr);
    EXPECT_LT((moved->centre - (solids[0].centre + believed_shift)).norm(), 0.01) << "moved with the robot's belief";
  }
  solids[0].centre += believed_shift + slip;
  Isometry3 T;
  // A view that sees two of its sides (one side alone fixes the shift only across it).
  const RgbdFrame f = render(solids, {0.25, -0.4, 0.45}, solids[0].centre, &T, 10);
  const auto rep = mapper.add_keyframe(f, T, {});
  // (the unmoved cup, seen from a new side, may start an object that is merged back)
  EXPECT_EQ(rep.created, rep.merged);
  const ObjectMap m = mapper.map();
  EXPECT_EQ(m.objects.size(), 2u) << "no duplicate of the moved box";
  const MapObject* after = find(m, "box");
  ASSERT_NE(after, nullptr);
  EXPECT_EQ(after->id, box_id);
  // As close as the map had the box before the move (the view only re-places the points).
  EXPECT_LT((after->centre.head<2>() - solids[0].centre.head<2>()).norm(), error_before.norm() + 0.002)
      << "before the move the map box was " << error_before.transpose() << " m off; after " << (after->centre - solids[0].centre).transpose() << " half " << after->half_extents.transpose() << " yaw " << after->rpy.z();
  ASSERT_EQ(mapper.moved_alignments().size(), 1u);
  EXPECT_TRUE(mapper.moved_alignments()[0].ok) << mapper.moved_alignments()[0].why;
  EXPECT_NEAR(mapper.moved_alignments()[0].shift_m, slip.norm(), 0.003)
      << "turn " << mapper.moved_alignments()[0].turn_rad << " pairs " << mapper.moved_alignments()[0].pairs;
}

TEST(ObjectMapper, ARemovedObjectIsForgotten) {
  ObjectMapper mapper = mapped_desk();
  const ObjectMap before = mapper.map();
  const MapObject* cup = find(before, "cup");
  ASSERT_NE(cup, nullptr);
  EXPECT_TRUE(mapper.remove_object(cup->id));
  EXPECT_FALSE(mapper.remove_object(cup->id));
  EXPECT_EQ(find(mapper.map(), "cup"), nullptr);
  EXPECT_EQ(mapper.map().objects.size(), 1u);
}

// A block put into a cup lies inside the cup's solid: the class-confusion merge would make one
// object of them. Told that the robot put it there, the mapper keeps both.
TEST(ObjectMapper, AnObjectPutInsideAnotherIsNotMergedWithIt) {
  for (const bool told : {false, true}) {
    ObjectMapper mapper = mapped_desk();
    const ObjectMap before = mapper.map();
    const MapObject* box = find(before, "box");
    const MapObject* cup = find(before, "cup");
    ASSERT_TRUE(box && cup);
    // The cup moved into the box's place (as a block into a cup: most of it inside).
    Isometry3 T_new_old = Isometry3::Identity();
    T_new_old.translation() = Eigen::Vector3d(box->centre.x() - cup->centre.x(), box->centre.y() - cup->centre.y(), 0.0);
    ASSERT_TRUE(mapper.move_object(cup->id, T_new_old));
    if (told) {
      ASSERT_TRUE(mapper.set_inside(cup->id, box->id));
    }
    EXPECT_FALSE(mapper.set_inside(cup->id, 999));
    std::vector<TrueSolid> now = {desk()[0]};  // the box hides the cup now
    Isometry3 T;
    mapper.add_keyframe(render(now, kEyes[0], kTarget, &T, 10), T, {});
    EXPECT_EQ(mapper.map().objects.size(), told ? 2u : 1u) << (told ? "kept apart" : "merged, as before");
  }
}

// Issue 18: twelve views all around the box and the cup, as an exploration maps them: the
// incremental forest, the warm-started circles and optimisation keep both objects on their true
// solids, as the forest refitted from scratch at every keyframe does (its maps within a few mm).
TEST(ObjectMapper, ARingOfViewsWithTheIncrementalStagesMatchesTheTruth) {
  const auto solids = desk();
  std::vector<RgbdFrame> frames;
  std::vector<Isometry3> poses;
  const Eigen::Vector3d centre(0.46, 0.0, 0.0);
  for (int k = 0; k < 12; ++k) {
    const double a = 2.0 * M_PI * k / 12.0;
    Isometry3 T;
    frames.push_back(render(solids, centre + Eigen::Vector3d(0.32 * std::cos(a), 0.32 * std::sin(a), 0.40), centre, &T,
                            static_cast<uint64_t>(k)));
    poses.push_back(T);
  }
  auto map_with = [&](bool incremental) {
    ObjectMapperOptions o;
    o.incremental_isolation = incremental;
    ObjectMapper mapper(shapes(), o);
    mapper.set_table_plane(TablePlane{});
    for (size_t k = 0; k < frames.size(); ++k) mapper.add_keyframe(frames[k], poses[k], {});
    return mapper.map();
  };
  const ObjectMap fast = map_with(true), scratch = map_with(false);
  ASSERT_EQ(fast.objects.size(), 2u);
  ASSERT_EQ(scratch.objects.size(), 2u);
  for (const auto& t : solids) {
    const MapObject* a = find(fast, t.class_name);
    const MapObject* b = find(scratch, t.class_name);
    ASSERT_NE(a, nullptr) << t.class_name;
    ASSERT_NE(b, nullptr) << t.class_name;
    EXPECT_EQ(a->shape, t.shape);
    EXPECT_GT(eval::iou_3d(solid_of(*a), solid_of(t)), 0.9) << t.class_name;  // measured: box 0.97, cup > 0.99
    EXPECT_LT((a->centre - t.centre).norm(), 0.003) << t.class_name;
    EXPECT_LT((a->centre - b->centre).norm(), 0.002) << t.class_name;
    EXPECT_LT((a->half_extents - b->half_extents).cwiseAbs().maxCoeff(), 0.002) << t.class_name;
  }
}
