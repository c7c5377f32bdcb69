// The object-driven utility f, H_IoU, H_V, s(x), the stop rule and VolumeHistory (SPEC 4).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "activemap/slam/completeness/completeness_map.hpp"
#include "activemap/slam/nbv/view_utility.hpp"
#include "synthetic_scene.hpp"

using namespace activemap::slam;
using namespace activemap::slam::completeness;
using namespace activemap::slam::nbv;
using synthetic::box_object;
using synthetic::look_at;
using synthetic::render;
using synthetic::solid_of;

namespace {

MapObject cube(int id = 1, double x = 0.4, double y = 0.0) {
  return box_object(id, {x, y, 0.05}, {0.05, 0.05, 0.05});
}
ObjectMap map_of(std::vector<MapObject> o) {
  ObjectMap m;
  m.objects = std::move(o);
  return m;
}
const Isometry3 kTop = look_at({0.4, 0.0, 0.5}, {0.4, 0.0, 0.0});

}  // namespace

TEST(VolumeHistory, GaussianLikelihoodOfTheLatestVolume) {
  VolumeHistory h;
  ObjectMap m = map_of({cube()});
  EXPECT_EQ(h.count(1), 0);
  EXPECT_EQ(h.p_v(1), 0.0);
  h.add(m);
  EXPECT_EQ(h.count(1), 1);
  EXPECT_EQ(h.p_v(1), 0.0);  // fewer than 2 estimates
  h.add(m);
  EXPECT_NEAR(h.p_v(1), 1.0, 1e-12);  // unchanged volume: z = 0
  m.objects[0].half_extents.x() *= 1.1;  // V_2 = 1.1 V: z = 0.1 V / (0.1 V) = 1
  h.add(m);
  EXPECT_NEAR(h.p_v(1), std::exp(-0.5), 1e-9);
  m.objects[0].half_extents.x() = 0.05 * 1.2;  // V_3 = 1.2 V, mean(V_0..2) = 1.0333 V
  h.add(m);
  const double mean = (1.0 + 1.0 + 1.1) / 3.0, z = (1.2 - mean) / (0.1 * mean);
  EXPECT_NEAR(h.p_v(1), std::exp(-0.5 * z * z), 1e-9);
  EXPECT_EQ(h.count(1), 4);
}

TEST(VolumeHistory, SkipsInvalidObjectsAndKeepsTheHistoryOfObjectsGone) {
  VolumeHistory h;
  ObjectMap m = map_of({cube(1), box_object(2, {0.2, 0, 0}, {0.05, 0.05, 0.0})});
  h.add(m);
  h.add(m);
  EXPECT_EQ(h.count(1), 2);
  EXPECT_EQ(h.count(2), 0);
  h.add(ObjectMap{});
  EXPECT_EQ(h.count(1), 2);
  // A cylinder's volume is pi r^2 h.
  VolumeHistory c;
  MapObject can = synthetic::cylinder_object(5, {0.4, 0, 0.05}, 0.03, 0.05);
  c.add(map_of({can}));
  can.half_extents.z() = 0.055;  // +10 %
  c.add(map_of({can}));
  EXPECT_NEAR(c.p_v(5), std::exp(-0.5), 1e-9);
}

TEST(ViewUtility, StillUncertainUnlessObservedAndTheVolumeHasSettled) {
  VolumeHistory settled, young;
  const ObjectMap m = map_of({cube()});
  for (int i = 0; i < 3; ++i) settled.add(m);
  for (int i = 0; i < 2; ++i) young.add(m);
  ObjectCompleteness c;
  c.object_id = 1;
  c.normalised_entropy = 0.3;  // H_bar < 0.5
  c.occupied_ratio = 0.1;
  EXPECT_EQ(object_still_uncertain(c, settled), 0);
  EXPECT_EQ(object_still_uncertain(c, young), 1);  // fewer than 3 volume estimates
  c.normalised_entropy = 0.6;
  EXPECT_EQ(object_still_uncertain(c, settled), 1);  // neither H_bar < 0.5 nor R_o > 0.5
  c.occupied_ratio = 0.6;
  EXPECT_EQ(object_still_uncertain(c, settled), 0);  // R_o > 0.5
  VolumeHistory moving = settled;
  ObjectMap bigger = m;
  bigger.objects[0].half_extents.x() *= 1.1;  // p_V = 0.61 < 0.8
  moving.add(bigger);
  EXPECT_EQ(object_still_uncertain(c, moving), 1);
}

TEST(ViewUtility, ExplorationStopsWhenEveryObjectIsDone) {
  CompletenessMap grids;
  VolumeHistory volumes;
  const ObjectMap m = map_of({cube()});
  EXPECT_FALSE(exploration_done(grids, m, volumes));  // no grid yet
  for (int i = 0; i < 3; ++i) volumes.add(m);
  for (int i = 0; i < 10; ++i) grids.update(m, render({solid_of(cube())}, kTop), kTop);
  EXPECT_FALSE(exploration_done(grids, m, volumes));  // the sides are unknown: H_bar 0.58
  const std::vector<Isometry3> sides = {look_at({0.9, 0.0, 0.05}, {0.4, 0.0, 0.05}),
                                        look_at({-0.1, 0.0, 0.05}, {0.4, 0.0, 0.05}),
                                        look_at({0.4, 0.5, 0.05}, {0.4, 0.0, 0.05}),
                                        look_at({0.4, -0.5, 0.05}, {0.4, 0.0, 0.05})};
  for (const auto& T : sides)
    for (int i = 0; i < 10; ++i) grids.update(m, render({solid_of(cube())}, T), T);
  EXPECT_EQ(grids.stats(1)->occupied, 500);
  EXPECT_TRUE(exploration_done(grids, m, volumes));
  // A second, unseen object keeps the exploration going.
  const ObjectMap two = map_of({cube(), cube(2, 0.4, 0.3)});
  EXPECT_FALSE(exploration_done(grids, two, volumes));
}

TEST(ViewUtility, PrefersTheViewThatSeesTheUnseenSide) {
  CompletenessMap grids;
  VolumeHistory volumes;
  const ObjectMap m = map_of({cube()});
  for (int i = 0; i < 3; ++i) {
    grids.update(m, render({solid_of(cube())}, kTop), kTop);
    volumes.add(m);
  }
  const PinholeCamera K;
  const ViewScore top = score_view(grids, m, volumes, look_at({0.42, 0.02, 0.5}, {0.4, 0.0, 0.0}), K);
  const ViewScore side = score_view(grids, m, volumes, look_at({0.85, 0.0, 0.2}, {0.4, 0.0, 0.05}), K);
  ASSERT_EQ(top.objects.size(), 1u);
  ASSERT_EQ(side.objects.size(), 1u);
  EXPECT_GT(side.utility, 1.5 * top.utility);
  EXPECT_GT(side.objects[0].visible_entropy, top.objects[0].visible_entropy);
  // The features: R_o = 0.2, H_bar from the stats, one object so no IoU, settled volume.
  const auto& x = side.objects[0];
  EXPECT_NEAR(x.occupied_ratio, 0.2, 1e-12);
  EXPECT_NEAR(x.normalised_entropy, grids.stats(1)->normalised_entropy, 1e-12);
  EXPECT_EQ(x.r_iou, 0.0);
  EXPECT_EQ(x.h_iou, 0.0);
  EXPECT_NEAR(x.p_v, 1.0, 1e-12);
  EXPECT_NEAR(x.h_v, 0.0, 1e-12);
  EXPECT_EQ(x.s, 1);
  EXPECT_NEAR(x.term, 0.8 * x.visible_entropy, 1e-9);
  EXPECT_NEAR(side.utility, x.term, 1e-12);
}

TEST(ViewUtility, OcclusionTermsAndThePenalisingVariant) {
  // Two cubes one behind the other from a low side view: their boxes overlap.
  CompletenessMap grids;
  VolumeHistory volumes;
  const ObjectMap m = map_of({cube(1, 0.4, 0.0), cube(2, 0.55, 0.06)});
  grids.update(m, RgbdFrame{}, kTop);
  volumes.add(m);
  volumes.add(m);
  const Isometry3 T = look_at({0.9, 0.1, 0.15}, {0.45, 0.0, 0.05});
  const PinholeCamera K;
  UtilityOptions plain, penalised;
  penalised.occlusion_penalty = true;
  const ViewScore a = score_view(grids, m, volumes, T, K, plain);
  const ViewScore b = score_view(grids, m, volumes, T, K, penalised);
  ASSERT_EQ(a.objects.size(), 2u);
  ASSERT_EQ(b.objects.size(), 2u);
  double sum = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& x = a.objects[i];
    EXPECT_GT(x.r_iou, 0.0);
    EXPECT_NEAR(x.h_iou, -(x.r_iou / 2) * std::log(x.r_iou / 2), 1e-12);
    EXPECT_NEAR(x.p_v, 1.0, 1e-12);
    EXPECT_NEAR(x.term, (1.0 - x.occupied_ratio) * x.visible_entropy + 0.2 * (x.h_iou + x.h_v), 1e-9);
    EXPECT_NEAR(b.objects[i].term, x.term * (1.0 - x.r_iou), 1e-9);
    sum += x.term;
  }
  // Both boxes overlap only each other: the same IoU.
  EXPECT_NEAR(a.objects[0].r_iou, a.objects[1].r_iou, 1e-12);
  EXPECT_NEAR(a.utility, sum, 1e-9);
  EXPECT_LT(b.utility, a.utility);
}

TEST(ViewUtility, DoneObjectsAndHiddenObjectsAddNothing) {
  CompletenessMap grids;
  VolumeHistory volumes;
  const ObjectMap m = map_of({cube()});
  for (int i = 0; i < 3; ++i) volumes.add(m);
  const std::vector<Isometry3> views = {kTop, look_at({0.9, 0.0, 0.05}, {0.4, 0.0, 0.05}),
                                        look_at({-0.1, 0.0, 0.05}, {0.4, 0.0, 0.05}),
                                        look_at({0.4, 0.5, 0.05}, {0.4, 0.0, 0.05}),
                                        look_at({0.4, -0.5, 0.05}, {0.4, 0.0, 0.05})};
  for (const auto& T : views)
    for (int i = 0; i < 10; ++i) grids.update(m, render({solid_of(cube())}, T), T);
  const ViewScore done = score_view(grids, m, volumes, look_at({0.85, 0.0, 0.2}, {0.4, 0.0, 0.05}), PinholeCamera{});
  ASSERT_EQ(done.objects.size(), 1u);
  EXPECT_EQ(done.objects[0].s, 0);
  EXPECT_EQ(done.objects[0].term, 0.0);
  EXPECT_EQ(done.utility, 0.0);
  // A view looking away from the object: nothing in view.
  const ViewScore away = score_view(grids, m, volumes, look_at({0.4, 0.0, 0.5}, {0.4, 2.0, 0.5}), PinholeCamera{});
  EXPECT_TRUE(away.objects.empty());
  EXPECT_EQ(away.utility, 0.0);
}

// Beyond the paper (class_uncertainty): p_c = (k + 1) / (n + 2), H_c its binary entropy in the
// lambda term, and s(x) = 1 while p_c < 0.8; off by default (the paper's utility).
TEST(ViewUtility, AnObjectWhoseDetectionsDisagreeOnItsClassStaysUncertain) {
  MapObject o = cube();
  EXPECT_EQ(class_probability(o), 1.0);  // votes not counted
  o.observations = 4;
  o.class_votes = 3;  // one detection of another class
  EXPECT_NEAR(class_probability(o), 4.0 / 6.0, 1e-12);
  o.observations = 3;
  o.class_votes = 3;
  EXPECT_NEAR(class_probability(o), 0.8, 1e-12);  // three that agree: settled

  // A cube whose geometry is done (seen from all sides, volume settled).
  CompletenessMap grids;
  VolumeHistory volumes;
  ObjectMap m = map_of({cube()});
  for (int i = 0; i < 3; ++i) volumes.add(m);
  const std::vector<Isometry3> views = {kTop, look_at({0.9, 0.0, 0.05}, {0.4, 0.0, 0.05}),
                                        look_at({-0.1, 0.0, 0.05}, {0.4, 0.0, 0.05}),
                                        look_at({0.4, 0.5, 0.05}, {0.4, 0.0, 0.05}),
                                        look_at({0.4, -0.5, 0.05}, {0.4, 0.0, 0.05})};
  for (const auto& T : views)
    for (int i = 0; i < 10; ++i) grids.update(m, render({solid_of(cube())}, T), T);
  m.objects[0].observations = 4;
  m.objects[0].class_votes = 3;
  UtilityOptions with_class;
  with_class.class_uncertainty = true;
  EXPECT_TRUE(exploration_done(grids, m, volumes)) << "the paper's rule ignores the class";
  EXPECT_FALSE(exploration_done(grids, m, volumes, with_class));
  const Isometry3 side = look_at({0.85, 0.0, 0.2}, {0.4, 0.0, 0.05});
  const ViewScore plain = score_view(grids, m, volumes, side, PinholeCamera{});
  const ViewScore scored = score_view(grids, m, volumes, side, PinholeCamera{}, with_class);
  ASSERT_EQ(scored.objects.size(), 1u);
  EXPECT_EQ(plain.utility, 0.0);
  const auto& x = scored.objects[0];
  const double p = 4.0 / 6.0, h = -p * std::log(p) - (1 - p) * std::log(1 - p);
  EXPECT_NEAR(x.p_class, p, 1e-12);
  EXPECT_NEAR(x.h_class, h, 1e-12);
  EXPECT_EQ(x.s, 1);
  EXPECT_NEAR(x.term, (1.0 - x.occupied_ratio) * x.visible_entropy + 0.2 * (x.h_iou + x.h_v + x.h_class), 1e-9);
  EXPECT_GT(scored.utility, 0.0);
  // Seven of eight agree: settled again.
  m.objects[0].observations = 8;
  m.objects[0].class_votes = 7;
  EXPECT_TRUE(exploration_done(grids, m, volumes, with_class));
}
