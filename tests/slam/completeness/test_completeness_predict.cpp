// predict(): the ray-cast visible cells of a candidate view agree with what update() marks
// from the same pose on a depth image of the same solids.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "activemap/slam/completeness/completeness_map.hpp"
#include "synthetic_scene.hpp"

using namespace activemap::slam;
using namespace activemap::slam::completeness;
using synthetic::box_object;
using synthetic::cylinder_object;
using synthetic::look_at;
using synthetic::render;
using synthetic::solid_of;

namespace {

ObjectMap scene() {
  ObjectMap m;
  m.objects = {box_object(1, {0.40, 0.00, 0.05}, {0.05, 0.05, 0.05}),
               box_object(2, {0.55, 0.06, 0.03}, {0.03, 0.04, 0.03}),  // in front of 1 from +x
               cylinder_object(3, {0.35, 0.15, 0.06}, 0.035, 0.06),
               box_object(4, {0.30, -0.15, 0.08}, {0.04, 0.06, 0.08})};
  return m;
}

std::vector<synthetic::Solid> solids(const ObjectMap& m) {
  std::vector<synthetic::Solid> s;
  for (const auto& o : m.objects) s.push_back(solid_of(o));
  return s;
}

}  // namespace

TEST(CompletenessPredict, VisibleCellsAgreeWithWhatAnUpdateMarks) {
  const ObjectMap map = scene();
  const std::vector<Isometry3> views = {look_at({0.85, 0.10, 0.25}, {0.4, 0.0, 0.05}),
                                        look_at({0.40, 0.45, 0.35}, {0.4, 0.0, 0.05}),
                                        look_at({0.05, -0.30, 0.40}, {0.4, 0.0, 0.05}),
                                        look_at({0.40, 0.0, 0.60}, {0.4, 0.0, 0.0})};
  for (const auto& T : views) {
    CompletenessMap grids;
    grids.update(map, RgbdFrame{}, T);
    const auto predicted = grids.predict(map, T, PinholeCamera{});
    grids.update(map, render(solids(map), T), T);
    int total = 0;
    for (const auto& pv : predicted) {
      const auto s = grids.stats(pv.object_id);
      ASSERT_TRUE(s);
      const int marked = s->cells - s->unknown;
      total += pv.visible_cells;
      // Cells whose rounded centre pixel lands just across an occluding edge may differ.
      EXPECT_NEAR(marked, pv.visible_cells, 2 + 0.03 * pv.visible_cells) << "object " << pv.object_id;
      // The map is exact: what is seen is occupied, but for a cell whose rounded centre
      // pixel falls just off its own silhouette onto the table behind.
      EXPECT_LE(s->free, 1 + 0.02 * pv.visible_cells);
      EXPECT_TRUE(pv.in_view);
      EXPECT_GT(pv.x2, pv.x1);
      EXPECT_GT(pv.y2, pv.y1);
      EXPECT_NEAR(pv.visible_entropy, pv.visible_cells * std::numbers::ln2, 1e-3 * pv.visible_cells + 1e-9);
    }
    EXPECT_GT(total, 100);
  }
}

TEST(CompletenessPredict, OccludedObjectIsInTheImageButHasNoVisibleCells) {
  ObjectMap map;
  map.objects = {box_object(1, {0.40, 0.0, 0.03}, {0.03, 0.03, 0.03}),
                 box_object(2, {0.60, 0.0, 0.10}, {0.05, 0.10, 0.10})};  // a wall in front of it
  const Isometry3 T = look_at({0.9, 0.0, 0.05}, {0.4, 0.0, 0.03});
  CompletenessMap grids;
  const auto pv = grids.predict(map, T, PinholeCamera{});
  ASSERT_EQ(pv.size(), 2u);
  EXPECT_EQ(pv[0].object_id, 1);
  EXPECT_TRUE(pv[0].in_view);
  EXPECT_EQ(pv[0].visible_cells, 0);
  EXPECT_GT(pv[1].visible_cells, 0);
}

TEST(CompletenessPredict, ObjectsOutsideTheImageOrBehindTheCameraAreLeftOut) {
  ObjectMap map;
  map.objects = {box_object(1, {0.40, 0.0, 0.05}, {0.05, 0.05, 0.05}),
                 box_object(2, {-0.40, 0.0, 0.05}, {0.05, 0.05, 0.05})};
  const Isometry3 T = look_at({0.4, 0.0, 0.5}, {0.4, 0.0, 0.0});
  CompletenessMap grids;
  const auto pv = grids.predict(map, T, PinholeCamera{});
  ASSERT_EQ(pv.size(), 1u);
  EXPECT_EQ(pv[0].object_id, 1);
  EXPECT_EQ(pv[0].visible_cells, 100);
}

TEST(CompletenessPredict, UsesTheLatestEntropyAndRegridsStaleSolids) {
  ObjectMap map;
  map.objects = {box_object(1, {0.40, 0.0, 0.05}, {0.05, 0.05, 0.05})};
  const Isometry3 T = look_at({0.4, 0.0, 0.5}, {0.4, 0.0, 0.0});
  CompletenessMap grids;
  grids.update(map, render(solids(map), T), T);
  auto pv = grids.predict(map, T, PinholeCamera{});
  ASSERT_EQ(pv.size(), 1u);
  EXPECT_NEAR(pv[0].visible_entropy, 100 * cell_entropy(1.0 / (1.0 + std::exp(-0.85))), 1e-3);
  // The map's cube moved by 2 mm since the last update: predict lays a grid on the new
  // solid and carries the cells over.
  map.objects[0].centre.x() += 0.002;
  pv = grids.predict(map, T, PinholeCamera{});
  ASSERT_EQ(pv.size(), 1u);
  EXPECT_EQ(pv[0].visible_cells, 100);
  EXPECT_NEAR(pv[0].visible_entropy, 100 * cell_entropy(1.0 / (1.0 + std::exp(-0.85))), 1e-3);
}

// Not a speed test (tests check correctness); prints the cost of one predict() and one
// update() for 10-object scenes at 640 x 480 for docs/completeness.md.
namespace {
void time_scene(double scale) {
  ObjectMap map;
  for (int i = 0; i < 10; ++i) {
    const double x = 0.2 + 0.16 * scale * (i % 4), y = -0.3 + 0.2 * scale * (i / 4);
    const Eigen::Vector3d h = scale * Eigen::Vector3d(0.04, 0.03 + 0.005 * (i % 2), 0.04 + 0.01 * (i % 3));
    map.objects.push_back(box_object(i + 1, {x, y, h.z()}, h));
    map.objects.back().rpy.z() = 0.3 * i;
  }
  for (int i : {3, 7}) {
    map.objects[i].shape = ObjectShape::cylinder;
    map.objects[i].half_extents.y() = map.objects[i].half_extents.x();
  }
  const Isometry3 T = look_at({0.85, 0.35, 0.45}, {0.4, 0.0, 0.05});
  const RgbdFrame f = render(solids(map), T);  // axis-aligned stand-ins: only the cost matters
  CompletenessMap grids;
  grids.update(map, RgbdFrame{}, T);  // lay out the grids
  using clock = std::chrono::steady_clock;
  const int n = 50;
  auto t0 = clock::now();
  for (int i = 0; i < n; ++i) grids.update(map, f, T);
  const double update_ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count() / n;
  long cells = 0;
  t0 = clock::now();
  for (int i = 0; i < 4 * n; ++i) {
    const double a = 0.1 * i;
    const Isometry3 Tc = look_at({0.4 + 0.45 * std::cos(a), 0.45 * std::sin(a), 0.35 + 0.001 * i}, {0.4, 0.0, 0.05});
    for (const auto& pv : grids.predict(map, Tc, PinholeCamera{})) cells += pv.visible_cells;
  }
  const double predict_ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count() / (4 * n);
  int total = 0;
  for (const auto& s : grids.stats()) total += s.cells;
  // update() re-gridding all ten objects (every solid moved by 1 mm).
  t0 = clock::now();
  for (int i = 0; i < n; ++i) {
    for (auto& o : map.objects) o.centre.z() += (i % 2 ? -0.001 : 0.001);
    grids.update(map, f, T);
  }
  const double regrid_ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count() / n;
  std::printf("[timing] 10 objects x%.1f, %d cells: update %.3f ms, update+regrid-all %.3f ms, predict %.3f ms "
              "(mean %ld visible cells)\n",
              scale, total, update_ms, regrid_ms, predict_ms, cells / (4 * n));
  EXPECT_GT(cells, 0);
}
}  // namespace

TEST(CompletenessPredict, TimingOfTenObjects) {
  time_scene(1.0);  // 6-12 cm objects
  time_scene(2.0);  // 12-24 cm objects
}
