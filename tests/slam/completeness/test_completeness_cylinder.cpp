// Cylinder surface grids: the top disc and the unrolled side (SPEC 3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "activemap/slam/completeness/completeness_map.hpp"
#include "synthetic_scene.hpp"

using namespace activemap::slam;
using namespace activemap::slam::completeness;
using synthetic::cylinder_object;
using synthetic::look_at;
using synthetic::render;
using synthetic::solid_of;

namespace {

// r = 4 cm, h = 12 cm: the top disc has the cells of an 8 x 8 grid inside the circle,
// the side 25 columns (2 pi r / 1 cm) x 12 rows.
MapObject can() { return cylinder_object(3, {0.4, 0.0, 0.06}, 0.04, 0.06); }

int top_disc_cells() {
  int n = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const double x = -0.035 + 0.01 * i, y = -0.035 + 0.01 * j;
      if (x * x + y * y <= 0.04 * 0.04) ++n;
    }
  return n;
}

ObjectMap map_of(const MapObject& o) {
  ObjectMap m;
  m.objects = {o};
  return m;
}

}  // namespace

TEST(CompletenessCylinder, GridHasTheTopDiscAndTheUnrolledSide) {
  CompletenessMap grids;
  grids.update(map_of(can()), RgbdFrame{}, Isometry3::Identity());
  const auto s = grids.stats(3);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->cells, top_disc_cells() + 25 * 12);
  EXPECT_EQ(s->unknown, s->cells);
}

TEST(CompletenessCylinder, TopViewMarksTheDiscThenASideViewMarksTheNearHalfOfTheSide) {
  CompletenessMap grids;
  const ObjectMap map = map_of(can());
  const Isometry3 top = look_at({0.4, 0.0, 0.5}, {0.4, 0.0, 0.0});
  grids.update(map, render({solid_of(can())}, top), top);
  auto s = grids.stats(3);
  EXPECT_EQ(s->occupied, top_disc_cells());
  EXPECT_EQ(s->unknown, 25 * 12);

  const Isometry3 side = look_at({0.9, 0.0, 0.06}, {0.4, 0.0, 0.06});
  grids.update(map, render({solid_of(can())}, side), side);
  s = grids.stats(3);
  const int side_marked = s->occupied - top_disc_cells();
  // The columns whose normals face the camera beyond the 84 deg grazing limit: a bit less
  // than half of the 25.
  EXPECT_GE(side_marked, 9 * 12);
  EXPECT_LE(side_marked, 12 * 12);
  EXPECT_EQ(side_marked % 12, 0);  // whole columns
  EXPECT_EQ(s->free, 0);
}

TEST(CompletenessCylinder, CarriesCellsOverWhenTheCylinderBecomesACuboid) {
  // A shape change keeps the observations of the top (same face kind, same place).
  CompletenessMap grids;
  const Isometry3 top = look_at({0.4, 0.0, 0.5}, {0.4, 0.0, 0.0});
  grids.update(map_of(can()), render({solid_of(can())}, top), top);
  MapObject box = can();
  box.shape = ObjectShape::cuboid;
  grids.update(map_of(box), RgbdFrame{}, top);
  const auto s = grids.stats(3);
  EXPECT_EQ(s->cells, 64 + 4 * 8 * 12);
  // 52 of the 8 x 8 square's cell centres lie in the disc; 8 more have a disc cell 1 cm
  // away; the 4 corners (1.4 cm from the nearest) stay unknown.
  EXPECT_EQ(s->occupied, 60);
}
