// The exploration strategies of slam/nbv/strategy.hpp on synthetic candidates.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "activemap/slam/nbv/strategy.hpp"

namespace nbv = activemap::slam::nbv;
using activemap::slam::Isometry3;

namespace {
std::vector<Isometry3> ring_candidates(int n) {
  std::vector<Isometry3> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    Isometry3 T;
    activemap::slam::camera_look_at({0.4 + 0.3 * std::cos(a), 0.3 * std::sin(a), 0.4}, {0.4, 0.0, 0.0}, &T);
    out.push_back(T);
  }
  return out;
}

std::vector<int> chosen(nbv::Strategy& s, const std::vector<Isometry3>& cands, int steps) {
  std::vector<int> out;
  for (int k = 0; k < steps; ++k) {
    nbv::StrategyContext ctx;
    ctx.step = k;
    ctx.candidates = cands;
    const auto p = s.propose(ctx);
    if (p.stop || p.ranked.empty()) break;
    out.push_back(p.ranked.front().candidate);
  }
  return out;
}
// One unseen box on the table, no grids yet, no volume history: the object strategy's
// context over `cands` (the members outlive the context they fill).
struct OneBoxScene {
  activemap::slam::ObjectMap map;
  activemap::slam::completeness::CompletenessMap grids;
  nbv::VolumeHistory volumes;
  OneBoxScene(const Eigen::Vector3d& half_extents) {
    activemap::slam::MapObject box;
    box.id = 1;
    box.class_name = "box";
    box.centre = {0.4, 0.0, 0.05};
    box.half_extents = half_extents;
    map.objects.push_back(box);
  }
  nbv::StrategyContext context(const std::vector<Isometry3>& cands) const {
    nbv::StrategyContext ctx;
    ctx.candidates = cands;
    ctx.map = &map;
    ctx.grids = &grids;
    ctx.volumes = &volumes;
    return ctx;
  }
};
}  // namespace

TEST(Strategies, FactoryKnowsTheFourNames) {
  for (const char* n : {"init", "random", "coverage", "object"}) {
    auto s = nbv::make_strategy(n);
    ASSERT_TRUE(s) << n;
    EXPECT_EQ(s->name(), n);
  }
  EXPECT_FALSE(nbv::make_strategy("greedy"));
  EXPECT_EQ(nbv::strategy_names().size(), 4u);
}

TEST(Strategies, InitHasNoSteps) {
  auto s = nbv::make_strategy("init");
  nbv::StrategyContext ctx;
  ctx.candidates = ring_candidates(10);
  EXPECT_TRUE(s->propose(ctx).stop);
}

TEST(Strategies, RandomIsDeterministicPerSeedAndStaysWithinTheCandidates) {
  const auto cands = ring_candidates(120);
  nbv::StrategyOptions o;
  o.seed = 5;
  auto a = nbv::make_strategy("random", o), b = nbv::make_strategy("random", o);
  const auto va = chosen(*a, cands, 10), vb = chosen(*b, cands, 10);
  EXPECT_EQ(va.size(), 10u);
  EXPECT_EQ(va, vb);
  o.seed = 6;
  auto c = nbv::make_strategy("random", o);
  EXPECT_NE(chosen(*c, cands, 10), va);
  // Every proposal is one of the candidates, each exactly once per step.
  nbv::StrategyContext ctx;
  ctx.step = 3;
  ctx.candidates = cands;
  const auto p = a->propose(ctx);
  ASSERT_EQ(p.ranked.size(), cands.size());
  std::set<int> seen;
  for (const auto& v : p.ranked) {
    ASSERT_GE(v.candidate, 0);
    ASSERT_LT(v.candidate, static_cast<int>(cands.size()));
    EXPECT_TRUE(v.T_world_camera.isApprox(cands[static_cast<size_t>(v.candidate)]));
    seen.insert(v.candidate);
  }
  EXPECT_EQ(seen.size(), cands.size());
  // The budget stops it.
  ctx.step = o.max_steps;
  EXPECT_TRUE(a->propose(ctx).stop);
}

TEST(Strategies, CoverageSweepsTheDeskInLanesAtOneHeightLookingDown) {
  nbv::StrategyOptions o;
  o.desk_min = {0.1, -0.4};
  o.desk_max = {0.7, 0.4};
  o.desk_z = 0.0;
  o.coverage_height_m = 0.45;
  const auto sweep = nbv::coverage_sweep(o, 10);
  ASSERT_EQ(sweep.size(), 10u);
  // Sweep points: where each optical axis meets the desk.
  std::vector<Eigen::Vector2d> pts;
  for (const auto& T : sweep) {
    EXPECT_NEAR(T.translation().z(), 0.45, 1e-9);               // fixed height
    const Eigen::Vector3d axis = T.rotation().col(2);
    EXPECT_LT(axis.z(), -0.85);  // looking down (within ~32 deg of vertical)
    const double s = -T.translation().z() / axis.z();
    pts.push_back((T.translation() + s * axis).head<2>());
  }
  // Two lanes of five (lane x constant, y monotone, alternating direction).
  for (int l = 0; l < 2; ++l)
    for (int k = 1; k < 5; ++k) {
      const auto& a = pts[static_cast<size_t>(5 * l + k - 1)];
      const auto& b = pts[static_cast<size_t>(5 * l + k)];
      EXPECT_NEAR(a.x(), b.x(), 1e-9);
      if (l == 0) EXPECT_GT(b.y(), a.y()); else EXPECT_LT(b.y(), a.y());
    }
  EXPECT_GT(pts[5].x(), pts[0].x() + 0.2);
  EXPECT_NEAR(pts[4].y(), pts[5].y(), 1e-9);  // the turn: the next lane starts where the last ended
  for (const auto& p : pts) {                  // inside the desk
    EXPECT_GT(p.x(), 0.1);
    EXPECT_LT(p.x(), 0.7);
    EXPECT_GT(p.y(), -0.4);
    EXPECT_LT(p.y(), 0.4);
  }
  // The strategy proposes sweep point k at step k first, and the same every time.
  auto s = nbv::make_strategy("coverage", o);
  EXPECT_FALSE(s->uses_candidates());
  for (int k = 0; k < 10; ++k) {
    nbv::StrategyContext ctx;
    ctx.step = k;
    const auto p = s->propose(ctx);
    ASSERT_FALSE(p.stop);
    ASSERT_FALSE(p.ranked.empty());
    EXPECT_TRUE(p.ranked.front().T_world_camera.isApprox(sweep[static_cast<size_t>(k)]));
  }
  nbv::StrategyContext done;
  done.step = 10;
  EXPECT_TRUE(s->propose(done).stop);
}

TEST(Strategies, ObjectIsDeterministic) {
  const OneBoxScene scene({0.05, 0.04, 0.05});
  auto a = nbv::make_strategy("object"), b = nbv::make_strategy("object");
  ASSERT_TRUE(a);
  const nbv::StrategyContext ctx = scene.context(ring_candidates(60));
  const auto pa = a->propose(ctx), pb = b->propose(ctx);
  ASSERT_EQ(pa.ranked.size(), pb.ranked.size());
  for (size_t i = 0; i < pa.ranked.size(); ++i) EXPECT_EQ(pa.ranked[i].candidate, pb.ranked[i].candidate);
  for (size_t i = 1; i < pa.ranked.size(); ++i) EXPECT_GE(pa.ranked[i - 1].utility, pa.ranked[i].utility);
  ASSERT_FALSE(pa.ranked.empty());
  EXPECT_GT(pa.ranked.front().utility, 0.0);  // an unseen box in view: something to learn
  ASSERT_FALSE(pa.ranked.front().objects.empty());
  EXPECT_EQ(pa.ranked.front().objects.front().object_id, 1);
}

// The travel discount: on a ring of views around one box (utilities within a third of each
// other), with travel_scale_m a view next to the camera ranks first and the ranking follows
// f exp(-travel / scale); with scale 0 the ranking is by f alone.
TEST(Strategies, ObjectTravelDiscountPrefersTheNearerOfEqualViews) {
  const auto cands = ring_candidates(36);
  const OneBoxScene scene({0.05, 0.05, 0.05});
  nbv::StrategyContext ctx = scene.context(cands);
  ctx.camera_position = cands[9].translation() + Eigen::Vector3d(0.0, 0.0, 0.02);  // just above view 9
  nbv::StrategyOptions o;
  o.travel_scale_m = 0.3;
  auto near = nbv::make_strategy("object", o);
  const auto p = near->propose(ctx);
  ASSERT_FALSE(p.ranked.empty());
  for (const auto& v : p.ranked) {
    if (v.candidate != 9) continue;
    EXPECT_NEAR(v.travel_m, 0.02, 1e-9);
  }
  for (const auto& v : p.ranked) EXPECT_NEAR(v.rank_score, v.utility * std::exp(-v.travel_m / 0.3), 1e-9);
  for (size_t i = 1; i < p.ranked.size(); ++i) EXPECT_GE(p.ranked[i - 1].rank_score, p.ranked[i].rank_score);

  auto plain = nbv::make_strategy("object");  // travel_scale_m = 0: by f alone
  const auto q = plain->propose(ctx);
  for (size_t i = 1; i < q.ranked.size(); ++i) EXPECT_GE(q.ranked[i - 1].utility, q.ranked[i].utility);
  for (const auto& v : q.ranked) EXPECT_DOUBLE_EQ(v.rank_score, v.utility);
  // The utilities differ by up to a third around the ring (one side face or two), the
  // travel by up to 0.6 m: the discounted choice is next to the camera, the plain one need not be.
  ASSERT_FALSE(q.ranked.empty());
  EXPECT_LT(p.ranked.front().travel_m, 0.12);
  EXPECT_LE(p.ranked.front().travel_m, q.ranked.front().travel_m);
}
