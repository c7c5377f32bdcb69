// The desk survey of the object strategy (slam/nbv/desk_survey.hpp; beyond the paper): the
// cells a view sees, m after frames, the gain, the least surveyed targets, and the object
// strategy that keeps looking while the desk is not surveyed, on cases worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "activemap/slam/completeness/completeness_map.hpp"
#include "activemap/slam/nbv/desk_survey.hpp"
#include "activemap/slam/nbv/strategy.hpp"
#include "synthetic_scene.hpp"

using namespace activemap::slam;
using namespace activemap::slam::nbv;
using synthetic::look_at;

namespace {
// A 0.4 x 0.4 m desk at z = 0: 20 x 20 cells of 2 cm.
DeskSurvey small_desk() { return DeskSurvey({0.0, 0.0}, {0.4, 0.4}, 0.0); }
const Isometry3 kDown = look_at({0.2, 0.2, 0.3}, {0.201, 0.2, 0.0});
}  // namespace

// From 0.3 m straight down, the image (640 x 480, f = 525, 16 px margin) spans
// 0.3 * (320 - 16) / 525 = 0.174 m and 0.3 * (240 - 16) / 525 = 0.128 m either side: about
// 0.348 * 0.256 / 0.0004 = 223 cells, all within the range 525 * 0.03 / 32 = 0.49 m.
TEST(DeskSurvey, AViewRulesOutTheCellsItSeesInRangeAndNoOthers) {
  DeskSurvey s = small_desk();
  const PinholeCamera K;
  EXPECT_EQ(s.cols(), 20);
  EXPECT_EQ(s.rows(), 20);
  EXPECT_NEAR(s.range_m(K), 0.4922, 1e-3);
  EXPECT_DOUBLE_EQ(s.remaining(), 1.0);
  const double g = s.gain(kDown, K);
  const double cells = g / 0.5;  // detect_p 0.5, every m still 1
  EXPECT_GT(cells, 190);
  EXPECT_LT(cells, 250);
  s.add_frame(kDown, K);
  EXPECT_DOUBLE_EQ(s.mass(10, 10), 0.5);  // the cell under the camera
  EXPECT_DOUBLE_EQ(s.mass(0, 0), 1.0);    // a desk corner, 0.28 m off the axis: outside the image
  EXPECT_NEAR(s.remaining(), 1.0 - 0.5 * cells / 400.0, 1e-12);
  EXPECT_NEAR(s.gain(kDown, K), 0.5 * g, 1e-9);  // each seen cell has half its m left
  s.add_frame(kDown, K);
  EXPECT_DOUBLE_EQ(s.mass(10, 10), 0.25);
  // From 1 m up nothing is within range; looking away from the desk nothing is in the image.
  EXPECT_EQ(s.gain(look_at({0.2, 0.2, 1.0}, {0.201, 0.2, 0.0}), K), 0.0);
  EXPECT_EQ(s.gain(look_at({0.2, 0.2, 0.3}, {0.201, 0.2, 0.9}), K), 0.0);
}

TEST(DeskSurvey, TheTargetsAreTheLeastSurveyedParts) {
  DeskSurvey s(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.8, 0.4), 0.0);
  const PinholeCamera K;
  // Survey the left half (x < 0.4) well: frames from 0.3 m over x = 0.1 .. 0.3.
  for (double x : {0.1, 0.2, 0.3})
    for (int i = 0; i < 4; ++i) s.add_frame(look_at({x, 0.2, 0.3}, {x + 0.001, 0.2, 0.0}), K);
  const auto t = s.targets(2);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_GT(t[0].x(), 0.45);  // the untouched right half first
  EXPECT_GT(t[1].x(), 0.45);
  EXPECT_GE(std::abs(t[0].x() - t[1].x()) + std::abs(t[0].y() - t[1].y()), 0.2 - 1e-9);  // clear of each other
  EXPECT_DOUBLE_EQ(t[0].z(), 0.0);
  // With every cell ruled out there is no target left.
  DeskSurvey done = small_desk();
  for (int i = 0; i < 40; ++i)
    for (double x : {0.05, 0.2, 0.35})
      for (double y : {0.05, 0.2, 0.35}) done.add_frame(look_at({x, y, 0.3}, {x + 0.001, y, 0.0}), K);
  EXPECT_LT(done.remaining(), 1e-6);
  EXPECT_TRUE(done.targets(2).empty());
}

TEST(DeskSurvey, BadDesksAndOptionsAreRefused) {
  EXPECT_THROW(DeskSurvey({0.0, 0.0}, {0.0, 0.4}, 0.0), std::invalid_argument);
  EXPECT_THROW(DeskSurvey({0.0, 0.0}, {std::nan(""), 0.4}, 0.0), std::invalid_argument);
  DeskSurveyOptions o;
  o.detect_p = 0.0;
  EXPECT_THROW(DeskSurvey({0.0, 0.0}, {0.4, 0.4}, 0.0, o), std::invalid_argument);
  o.detect_p = std::nan("");
  EXPECT_THROW(DeskSurvey({0.0, 0.0}, {0.4, 0.4}, 0.0, o), std::invalid_argument);
}

// The object strategy with the survey, on an empty map (nothing to refine): the candidate
// over the unsurveyed half ranks first, ranked by survey_weight ln 2 g; once the desk is
// surveyed it stops, and without the survey it stops at once.
TEST(DeskSurvey, TheObjectStrategyLooksWhereTheDeskIsNotSurveyedAndStopsWhenItIs) {
  const PinholeCamera K;
  DeskSurvey survey(Eigen::Vector2d(0.2, -0.4), Eigen::Vector2d(0.6, 0.4), 0.0);
  for (double y : {-0.35, -0.25, -0.15, -0.05})
    for (int i = 0; i < 4; ++i) survey.add_frame(look_at({0.4, y, 0.3}, {0.401, y, 0.0}), K);
  ObjectMap map;
  completeness::CompletenessMap grids;
  VolumeHistory volumes;
  StrategyContext ctx;
  ctx.map = &map;
  ctx.grids = &grids;
  ctx.volumes = &volumes;
  ctx.K = K;
  for (double y : {-0.3, -0.1, 0.1, 0.3}) ctx.candidates.push_back(look_at({0.4, y, 0.3}, {0.401, y, 0.0}));
  ctx.survey = &survey;
  StrategyOptions so;
  so.survey_weight = 0.5;
  auto strategy = make_strategy("object", so);
  ASSERT_TRUE(strategy);
  const StrategyStep step = strategy->propose(ctx);
  ASSERT_FALSE(step.stop) << step.why;
  ASSERT_EQ(step.ranked.size(), 4u);
  EXPECT_GT(step.ranked.front().T_world_camera.translation().y(), 0.0);
  EXPECT_NEAR(step.ranked.front().survey_gain, survey.gain(step.ranked.front().T_world_camera, K), 1e-12);
  EXPECT_NEAR(step.ranked.front().rank_score, 0.5 * std::numbers::ln2 * step.ranked.front().survey_gain, 1e-9);
  EXPECT_LT(step.ranked.back().survey_gain, step.ranked.front().survey_gain);
  // Without the survey the empty map gives nothing to rank for: every candidate scores 0.
  StrategyOptions paper;
  auto plain = make_strategy("object", paper);
  const StrategyStep p = plain->propose(ctx);
  for (const auto& v : p.ranked) EXPECT_EQ(v.rank_score, 0.0);
  // A certain cube (seen from the top and four sides ten times each, three equal volumes:
  // s(x) = 0): the object stop rule holds, but the survey keeps the strategy going ...
  map.objects.push_back(synthetic::box_object(1, {0.4, 0.0, 0.05}, {0.05, 0.05, 0.05}));
  for (int i = 0; i < 3; ++i) volumes.add(map);
  for (const auto& T : {look_at({0.4, 0.0, 0.5}, {0.4, 0.0, 0.0}), look_at({0.9, 0.0, 0.05}, {0.4, 0.0, 0.05}),
                        look_at({-0.1, 0.0, 0.05}, {0.4, 0.0, 0.05}), look_at({0.4, 0.5, 0.05}, {0.4, 0.0, 0.05}),
                        look_at({0.4, -0.5, 0.05}, {0.4, 0.0, 0.05})})
    for (int i = 0; i < 10; ++i) grids.update(map, synthetic::render({synthetic::solid_of(map.objects[0])}, T), T);
  ASSERT_TRUE(exploration_done(grids, map, volumes, so.utility));
  EXPECT_TRUE(plain->propose(ctx).stop);
  const StrategyStep going = make_strategy("object", so)->propose(ctx);
  EXPECT_FALSE(going.stop) << going.why;
  EXPECT_GT(going.ranked.front().T_world_camera.translation().y(), 0.0);
  // ... until the desk is surveyed: then it stops, saying so.
  for (int i = 0; i < 30; ++i)
    for (double y : {-0.35, -0.25, -0.15, -0.05, 0.05, 0.15, 0.25, 0.35})
      for (double x : {0.25, 0.4, 0.55}) survey.add_frame(look_at({x, y, 0.3}, {x + 0.001, y, 0.0}), K);
  ASSERT_LE(survey.remaining(), so.survey_done);
  const StrategyStep done = make_strategy("object", so)->propose(ctx);
  EXPECT_TRUE(done.stop);
  EXPECT_NE(done.why.find("the desk is surveyed"), std::string::npos) << done.why;
}
