// Per-call cost of the object-map parts (slam/objects, slam/eval).
#include <benchmark/benchmark.h>

#include <numbers>
#include <random>

#include "activemap/slam/eval/iou_footprint.hpp"
#include "activemap/slam/eval/iou_solid.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/objects/initial_pose.hpp"
#include "activemap/slam/objects/isolation_forest.hpp"
#include "activemap/slam/objects/mann_whitney.hpp"
#include "activemap/slam/objects/optimise_object.hpp"
#include "activemap/slam/objects/projected_iou.hpp"
#include "activemap/slam/objects/slice_refinement.hpp"
#include "activemap/slam/objects/tight_box.hpp"
#include "activemap/slam/objects/yaw_line_score.hpp"

using namespace activemap::slam;
using namespace activemap::slam::objects;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

OrientedBox box(double yaw) {
  OrientedBox b;
  b.centre = {0.42, 0.05, 0.05};
  b.R_world_object = rotation_from_rpy(0, 0, yaw);
  b.half_extents = {0.06, 0.04, 0.05};
  return b;
}

std::vector<Eigen::Vector3d> face_points(const OrientedBox& b, int per_face, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 0.001);
  std::vector<Eigen::Vector3d> pts;
  for (int f = 0; f < 5; ++f)
    for (int i = 0; i < per_face; ++i) {
      Eigen::Vector3d l(u(rng), u(rng), u(rng));
      if (f < 4)
        l[f / 2] = (f % 2) ? -1.0 : 1.0;
      else
        l.z() = 1.0;
      pts.push_back(b.centre + b.R_world_object * l.cwiseProduct(b.half_extents) +
                    Eigen::Vector3d(n(rng), n(rng), n(rng)));
    }
  return pts;
}

Isometry3 look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  Isometry3 T;
  camera_look_at(eye, target, &T);
  return T;
}

std::vector<LineSegment2> edges(const OrientedBox& b, const Isometry3& T,
                                const PinholeCamera& cam) {
  std::vector<LineSegment2> out;
  const auto c = b.corners_world();
  for (const auto& [i, j] : kBoxEdges) {
    const auto a = cam.project(T.inverse() * c[i]), e = cam.project(T.inverse() * c[j]);
    if (a && e) out.push_back({*a, *e});
  }
  return out;
}
}  // namespace

static void BM_IsolationForest(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0.0, 0.02);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(g(rng), g(rng), g(rng));
  for (auto _ : state) benchmark::DoNotOptimize(isolation_forest(pts));
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_IsolationForest)->Arg(500)->Arg(2000)->Arg(8000)->Unit(benchmark::kMicrosecond);

static void BM_Iou3dCuboids(benchmark::State& state) {
  eval::ObjectSolid a, b;
  a.centre = {0.4, 0.1, 0.05};
  a.R_world_object = rotation_from_rpy(0.1, -0.2, 0.7);
  a.half_extents = {0.06, 0.04, 0.05};
  b = a;
  b.centre += Eigen::Vector3d(0.02, -0.01, 0.01);
  b.R_world_object = rotation_from_rpy(-0.05, 0.1, 0.4);
  for (auto _ : state) benchmark::DoNotOptimize(eval::iou_3d(a, b));
}
BENCHMARK(BM_Iou3dCuboids);

static void BM_Iou3dCuboidCylinder(benchmark::State& state) {
  const auto a = eval::ObjectSolid::cuboid("a", "box", {0.4, 0.1, 0.05}, 0.3, {0.05, 0.04, 0.05});
  const auto b = eval::ObjectSolid::cylinder("b", "cup", {0.42, 0.1, 0.06}, 0.04, 0.05);
  for (auto _ : state) benchmark::DoNotOptimize(eval::iou_3d(a, b));
}
BENCHMARK(BM_Iou3dCuboidCylinder);

static void BM_Iou2dRectangles(benchmark::State& state) {
  const auto a = eval::ObjectSolid::cuboid("a", "box", {0.4, 0.1, 0.05}, 0.3, {0.05, 0.04, 0.05});
  const auto b = eval::ObjectSolid::cuboid("b", "box", {0.42, 0.11, 0.05}, 0.1, {0.05, 0.03, 0.05});
  for (auto _ : state) benchmark::DoNotOptimize(eval::iou_2d(a, b));
}
BENCHMARK(BM_Iou2dRectangles);

static void BM_MannWhitney(benchmark::State& state) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0.0, 0.02);
  std::vector<Eigen::Vector3d> P, Q;
  for (int i = 0; i < 300; ++i) P.emplace_back(g(rng), g(rng), g(rng));
  for (int i = 0; i < 3000; ++i) Q.emplace_back(g(rng), g(rng), g(rng));
  for (auto _ : state) benchmark::DoNotOptimize(mann_whitney_test(P, Q));
}
BENCHMARK(BM_MannWhitney)->Unit(benchmark::kMicrosecond);

static void BM_SliceRefinement(benchmark::State& state) {
  const auto pts_world = face_points(box(0.0), 1000, 3);
  std::vector<Eigen::Vector3d> local;
  for (const auto& p : pts_world) local.push_back(p - box(0.0).centre);
  for (auto _ : state)
    benchmark::DoNotOptimize(refine_by_slice_sparsity(local, {0.065, 0.045, 0.05}));
}
BENCHMARK(BM_SliceRefinement)->Unit(benchmark::kMicrosecond);

// One candidate scored against one frame's object lines.
static void BM_LineYawScore(benchmark::State& state) {
  const PinholeCamera cam;
  const auto truth = box(20 * kDeg);
  const Isometry3 T = look_at({0.1, -0.1, 0.35}, truth.centre);
  auto lines = edges(truth, T, cam);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(100, 500);
  for (int i = 0; i < 20; ++i) lines.push_back({{u(rng), u(rng)}, {u(rng), u(rng)}});
  const auto det = *project_box_corners(truth, T, cam);
  const auto sel = select_object_lines(lines, det);
  const auto cand = box(17 * kDeg);
  for (auto _ : state) benchmark::DoNotOptimize(line_yaw_score(cand, T, cam, sel));
}
BENCHMARK(BM_LineYawScore);

// The whole initial pose: 30 + 1 candidates, tight boxes of 1000 points, 2 frames of lines.
static void BM_InitialCuboid(benchmark::State& state) {
  const PinholeCamera cam;
  const auto truth = box(20 * kDeg);
  const auto pts = face_points(truth, 200, 6);
  std::vector<LineView> views;
  for (const Eigen::Vector3d& eye :
       {Eigen::Vector3d(0.1, -0.1, 0.35), Eigen::Vector3d(0.2, 0.35, 0.3)}) {
    LineView v;
    v.T_world_camera = look_at(eye, truth.centre);
    v.camera = cam;
    v.detection = *project_box_corners(truth, v.T_world_camera, cam);
    v.lines = edges(truth, v.T_world_camera, cam);
    views.push_back(v);
  }
  for (auto _ : state)
    benchmark::DoNotOptimize(initial_cuboid(pts, Eigen::Vector3d::UnitZ(), views));
}
BENCHMARK(BM_InitialCuboid)->Unit(benchmark::kMicrosecond);

// 4 views, 1000 points (500 used), 8 line yaws, the table normal; perturbed start.
static void BM_OptimiseObject(benchmark::State& state) {
  const PinholeCamera cam;
  const auto truth = box(20 * kDeg);
  std::vector<ObjectObservation> obs;
  for (int k = 0; k < 4; ++k) {
    const double a = (30.0 + 90.0 * k) * kDeg;
    ObjectObservation o;
    o.T_world_camera = look_at(
        truth.centre + Eigen::Vector3d(0.35 * std::cos(a), 0.35 * std::sin(a), 0.3), truth.centre);
    o.camera = cam;
    o.detection = *project_box_corners(truth, o.T_world_camera, cam);
    obs.push_back(o);
  }
  const auto pts = face_points(truth, 200, 7);
  std::vector<double> yaws;
  for (int i = 0; i < 8; ++i) yaws.push_back(20 * kDeg + (i % 2) * 90 * kDeg);
  OrientedBox init = truth;
  init.centre += Eigen::Vector3d(0.012, -0.009, 0.006);
  init.R_world_object = rotation_from_rpy(1.5 * kDeg, -1 * kDeg, 25 * kDeg);
  init.half_extents += Eigen::Vector3d(0.012, -0.006, 0.008);
  for (auto _ : state)
    benchmark::DoNotOptimize(optimise_object(init, obs, pts, yaws, Eigen::Vector3d::UnitZ()));
}
BENCHMARK(BM_OptimiseObject)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
