// The object strategy's leads (slam/nbv/strategy.hpp, lead_view.hpp; beyond the paper):
// whether a view takes in a lead's box, views that take in open leads ranked first, at most
// lead_steps steps per lead, and a stop rule that waits for them, on a cube made certain by
// synthetic views (s(x) = 0).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "activemap/slam/completeness/completeness_map.hpp"
#include "activemap/slam/nbv/lead_view.hpp"
#include "activemap/slam/nbv/strategy.hpp"
#include "synthetic_scene.hpp"

using namespace activemap::slam;
using namespace activemap::slam::completeness;
using namespace activemap::slam::nbv;
using namespace synthetic;  // box_object, look_at, render, solid_of

namespace {
// A 4 cm lead box standing on the table at (x, y).
ViewLead lead_at(int id, double x, double y) {
  return {id, {x - 0.02, y - 0.02, 0.0}, {x + 0.02, y + 0.02, 0.04}};
}

// Candidates: each looks straight down at one point of a row along y at x = 0.4, from 0.45 m.
std::vector<Isometry3> row_of_views() {
  std::vector<Isometry3> out;
  for (int i = 0; i <= 8; ++i) {
    const double y = -0.4 + 0.1 * i;
    out.push_back(look_at({0.38, y, 0.45}, {0.4, y, 0.0}));
  }
  return out;
}

// The cube at (0.4, 0, 0.05), seen from the top and its four sides ten times each, three
// equal volumes: s(x) = 0, exploration_done.
struct CertainCube {
  ObjectMap map;
  CompletenessMap grids;
  VolumeHistory volumes;
  CertainCube() {
    map.objects.push_back(box_object(1, {0.4, 0.0, 0.05}, {0.05, 0.05, 0.05}));
    for (int i = 0; i < 3; ++i) volumes.add(map);
    const std::vector<Isometry3> views = {
        look_at({0.4, 0.0, 0.5}, {0.4, 0.0, 0.0}), look_at({0.9, 0.0, 0.05}, {0.4, 0.0, 0.05}),
        look_at({-0.1, 0.0, 0.05}, {0.4, 0.0, 0.05}), look_at({0.4, 0.5, 0.05}, {0.4, 0.0, 0.05}),
        look_at({0.4, -0.5, 0.05}, {0.4, 0.0, 0.05})};
    for (const auto& T : views)
      for (int i = 0; i < 10; ++i) grids.update(map, render({solid_of(map.objects[0])}, T), T);
  }
  StrategyContext context(int step, std::vector<ViewLead> leads) const {
    StrategyContext ctx;
    ctx.step = step;
    ctx.map = &map;
    ctx.grids = &grids;
    ctx.volumes = &volumes;
    ctx.candidates = row_of_views();
    ctx.leads = std::move(leads);
    return ctx;
  }
};
}  // namespace

// From 0.45 m straight down the image spans 0.45 * 320 / 525 = 27 cm either side: a 4 cm
// lead grown by 5 cm (14 cm across) at the image centre is in, 20 cm off along x it is
// cut, behind the camera or with NaNs it is not.
TEST(LeadView, AViewTakesInALeadOnlyWhenItsGrownBoxIsWellInsideTheImage) {
  const PinholeCamera K;
  const Isometry3 T = look_at({0.40, 0.0, 0.45}, {0.401, 0.0, 0.0});
  EXPECT_TRUE(view_takes_in_lead(lead_at(1, 0.40, 0.0), T, K));
  EXPECT_TRUE(view_takes_in_lead(lead_at(1, 0.40, 0.08), T, K));
  EXPECT_FALSE(view_takes_in_lead(lead_at(1, 0.40, 0.22), T, K));
  EXPECT_FALSE(view_takes_in_lead(lead_at(1, 0.62, 0.0), T, K));
  EXPECT_FALSE(view_takes_in_lead(lead_at(1, 0.40, 0.0), look_at({0.40, 0.0, 0.45}, {0.401, 0.0, 0.9}), K));
  ViewLead bad = lead_at(1, 0.40, 0.0);
  bad.max.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(view_takes_in_lead(bad, T, K));
  // Too close: the box's top 5 cm under the camera is nearer than min_depth_m.
  EXPECT_FALSE(view_takes_in_lead(lead_at(1, 0.40, 0.0), look_at({0.40, 0.0, 0.09}, {0.401, 0.0, 0.0}), K));
}

TEST(ObjectStrategyLeads, WithoutLeadsACertainMapStops) {
  const CertainCube c;
  ASSERT_TRUE(exploration_done(c.grids, c.map, c.volumes));
  StrategyOptions o;
  o.follow_leads = true;
  auto s = make_strategy("object", o);
  const StrategyStep step = s->propose(c.context(0, {}));
  EXPECT_TRUE(step.stop);
  EXPECT_EQ(step.why, "every object is certain (s(x) = 0 for all)");
}

TEST(ObjectStrategyLeads, AnOpenLeadComesFirstForAtMostLeadStepsSteps) {
  const CertainCube c;
  StrategyOptions o;
  o.follow_leads = true;
  o.lead_steps = 2;
  auto s = make_strategy("object", o);
  const std::vector<ViewLead> leads = {lead_at(7, 0.40, 0.30)};
  for (int step = 0; step < 2; ++step) {
    const StrategyContext ctx = c.context(step, leads);
    const StrategyStep p = s->propose(ctx);
    ASSERT_FALSE(p.stop) << step;
    ASSERT_EQ(p.ranked.size(), 9u);
    // The view over y = 0.3 (candidate 7) takes the lead in; so may its neighbours.
    EXPECT_EQ(p.ranked.front().leads, std::vector<int>{7});
    const Isometry3& best = ctx.candidates[static_cast<size_t>(p.ranked.front().candidate)];
    EXPECT_NEAR(best.translation().y(), 0.3, 0.11);
    bool seen_without = false;
    for (const auto& v : p.ranked) {
      const bool in = view_takes_in_lead(leads[0], ctx.candidates[static_cast<size_t>(v.candidate)], ctx.K, o.lead_view);
      EXPECT_EQ(!v.leads.empty(), in) << v.candidate;
      if (v.leads.empty()) seen_without = true;
      EXPECT_FALSE(seen_without && !v.leads.empty()) << "views with leads come first";
    }
  }
  // Two steps claimed by the lead: it is given up, and the certain map stops.
  const StrategyStep third = s->propose(c.context(2, leads));
  EXPECT_TRUE(third.stop);
  EXPECT_NE(third.why.find("no open lead is left to follow"), std::string::npos) << third.why;
}

TEST(ObjectStrategyLeads, LeadsAreIgnoredUnlessFollowed) {
  const CertainCube c;
  auto s = make_strategy("object");  // follow_leads off: the paper's stop rule
  const StrategyStep p = s->propose(c.context(0, {lead_at(7, 0.40, 0.30)}));
  EXPECT_TRUE(p.stop);
}

TEST(ObjectStrategyLeads, ALeadNoCandidateTakesInDoesNotHoldTheStop) {
  const CertainCube c;
  StrategyOptions o;
  o.follow_leads = true;
  auto s = make_strategy("object", o);
  const StrategyStep p = s->propose(c.context(0, {lead_at(3, 1.20, 0.0)}));  // 80 cm beyond the row
  EXPECT_TRUE(p.stop);
}
