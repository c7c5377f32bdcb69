// Real-size objects (issue 15): a 0.80 x 0.45 x 0.55 m cabinet on the floor, ray-cast at
// full resolution from 2 m with the sensor's depth noise (6 mm there), so that every view
// adds new 4 mm voxels. The points budget (ObjectMapperOptions::max_object_points) holds
// the object's points under it, and the capped mapper's box is nearly the uncapped one's,
// both close to the truth (the known answer).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "activemap/slam/eval/iou_solid.hpp"
#include "activemap/slam/mapping/object_mapper.hpp"
#include "activemap/slam/objects/oriented_box.hpp"

using namespace activemap::slam;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

struct Cabinet {
  Eigen::Vector3d centre{2.0, 0.0, 0.275};
  double yaw = 20.0 * kDeg;
  Eigen::Vector3d half{0.40, 0.225, 0.275};
  Eigen::Matrix3d R() const { return rotation_from_rpy(0.0, 0.0, yaw); }
};

// Distance along o + t d to the cabinet, or +inf (slabs in its frame).
double hit(const Cabinet& c, const Eigen::Vector3d& o_w, const Eigen::Vector3d& d_w) {
  const Eigen::Vector3d o = c.R().transpose() * (o_w - c.centre), d = c.R().transpose() * d_w;
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (std::abs(o[k]) > c.half[k]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (-c.half[k] - o[k]) / d[k], b = (c.half[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

// One view: depth of the cabinet and the floor z = 0 with sigma(z) = 1.2 mm + 1.9 mm (z - 0.4)^2,
// the cabinet's detection (its pixels' box grown by 2 px) and its projected edges as segments.
RgbdFrame render(const Cabinet& c, const Eigen::Vector3d& eye, Isometry3* T_wc, uint64_t index,
                 std::vector<LineSegment2>* lines) {
  RgbdFrame f;
  f.index = index;
  f.timestamp = static_cast<double>(index);
  f.K = PinholeCamera{};
  f.bgr = cv::Mat(f.K.height, f.K.width, CV_8UC3, cv::Scalar(128, 128, 128));
  f.depth = cv::Mat(f.K.height, f.K.width, CV_32FC1, cv::Scalar(0.0f));
  camera_look_at(eye, c.centre, T_wc);
  std::mt19937_64 rng(100 + index);
  std::normal_distribution<double> unit(0.0, 1.0);
  int x1 = 1 << 30, y1 = 1 << 30, x2 = -1, y2 = -1;
  const Eigen::Vector3d o = T_wc->translation();
  for (int v = 0; v < f.K.height; ++v)
    for (int u = 0; u < f.K.width; ++u) {
      const Eigen::Vector3d d = T_wc->linear() * f.K.backproject(u, v, 1.0);  // camera z = 1
      const double floor_t = d.z() < 0 ? -o.z() / d.z() : std::numeric_limits<double>::infinity();
      const double cab_t = hit(c, o, d);
      const double t = std::min(floor_t, cab_t);
      if (!std::isfinite(t) || t > 4.5) continue;
      const double sigma = 0.0012 + 0.0019 * (t - 0.4) * (t - 0.4);
      f.depth.at<float>(v, u) = static_cast<float>(t + sigma * unit(rng));
      if (cab_t <= floor_t) {
        x1 = std::min(x1, u);
        y1 = std::min(y1, v);
        x2 = std::max(x2, u);
        y2 = std::max(y2, v);
      }
    }
  Detection det;
  det.class_name = "box";
  det.score = 0.9;
  det.x1 = std::max(0, x1 - 2);
  det.y1 = std::max(0, y1 - 2);
  det.x2 = std::min(f.K.width - 1, x2 + 2);
  det.y2 = std::min(f.K.height - 1, y2 + 2);
  f.detections.push_back(det);
  objects::OrientedBox b;
  b.centre = c.centre;
  b.R_world_object = c.R();
  b.half_extents = c.half;
  const auto corners = b.corners_world();
  lines->clear();
  for (const auto& [i, j] : objects::kBoxEdges) {
    const auto pi = f.K.project(T_wc->inverse() * corners[static_cast<size_t>(i)]);
    const auto pj = f.K.project(T_wc->inverse() * corners[static_cast<size_t>(j)]);
    if (!pi || !pj) continue;
    LineSegment2 l;
    l.a = *pi;
    l.b = *pj;
    lines->push_back(l);
  }
  return f;
}

objects::ShapeTable shapes() {
  std::string error;
  auto t = objects::ShapeTable::parse("classes:\n  box: cuboid\n", "test", &error);
  EXPECT_TRUE(t) << error;
  return *t;
}

struct Mapped {
  std::vector<eval::ObjectSolid> solids;
  int most_points = 0;
};

// Eight views on a ring 2 m from the cabinet, 35 deg above the horizon.
Mapped map_cabinet(const Cabinet& c, int max_object_points) {
  ObjectMapperOptions o;
  o.max_object_points = max_object_points;
  ObjectMapper mapper(shapes(), o);
  mapper.set_table_plane(TablePlane{});
  Mapped m;
  for (int k = 0; k < 8; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 8.0, el = 35.0 * kDeg;
    const Eigen::Vector3d eye =
        c.centre +
        2.0 * Eigen::Vector3d(std::cos(el) * std::cos(a), std::cos(el) * std::sin(a), std::sin(el));
    Isometry3 T;
    std::vector<LineSegment2> lines;
    const RgbdFrame f = render(c, eye, &T, static_cast<uint64_t>(k), &lines);
    const MapperFrameReport rep = mapper.add_keyframe(f, T, lines);
    EXPECT_EQ(rep.skipped, 0) << "view " << k;
    m.most_points = std::max(m.most_points, rep.object_points);
  }
  m.solids = mapper.solids();
  return m;
}

eval::ObjectSolid truth(const Cabinet& c) {
  return eval::ObjectSolid::cuboid("cabinet", "box", c.centre, c.yaw, c.half);
}
}  // namespace

TEST(RealSizeObjects, ACappedCabinetHasTheUncappedBoxAndStaysUnderTheBudget) {
  const Cabinet c;
  const int budget = ObjectMapperOptions{}.max_object_points;
  ASSERT_GT(budget, 0) << "the mapper has a points budget by default";
  const Mapped capped = map_cabinet(c, budget);
  const Mapped uncapped = map_cabinet(c, 0);
  ASSERT_EQ(capped.solids.size(), 1u);
  ASSERT_EQ(uncapped.solids.size(), 1u);
  EXPECT_GT(uncapped.most_points, 2 * budget) << "without the budget the points grow past it";
  EXPECT_LE(capped.most_points, budget);
  const auto& a = capped.solids[0];
  const auto& b = uncapped.solids[0];
  EXPECT_GT(eval::iou_3d(a, b), 0.95)
      << "capped and uncapped boxes: " << a.centre.transpose() << " / "
      << a.half_extents.transpose() << " vs " << b.centre.transpose() << " / "
      << b.half_extents.transpose() << "; yaw " << a.yaw() << " vs " << b.yaw();
  EXPECT_LT((a.centre - b.centre).norm(), 0.01);
  EXPECT_LT((a.half_extents - b.half_extents).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_GT(eval::iou_3d(a, truth(c)), 0.85) << "the capped box against the truth";
  EXPECT_GT(eval::iou_3d(b, truth(c)), 0.85) << "the uncapped box against the truth";
}
