// `object`: the object-driven NBV (SPEC 4): every candidate scored by the utility f, best
// first (optionally discounted by the camera's travel to it, see strategy.hpp); stops when
// s(x) = 0 for every object of the map, or when the budget is spent.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "strategies.hpp"

namespace activemap::slam::nbv::detail {
namespace {
class ObjectStrategy final : public Strategy {
 public:
  explicit ObjectStrategy(const StrategyOptions& o) : o_(o) {}
  std::string name() const override { return "object"; }
  bool uses_candidates() const override { return true; }
  StrategyStep propose(const StrategyContext& ctx) override {
    StrategyStep s;
    if (budget_spent(ctx, o_.max_steps, &s)) return s;
    if (ctx.grids && ctx.map && ctx.volumes && exploration_done(*ctx.grids, *ctx.map, *ctx.volumes)) {
      s.stop = true;
      s.why = "every object is certain (s(x) = 0 for all)";
      return s;
    }
    std::vector<ViewProposal> all;
    for (size_t i = 0; i < ctx.candidates.size(); ++i) {
      ViewProposal p;
      p.T_world_camera = ctx.candidates[i];
      p.candidate = static_cast<int>(i);
      if (ctx.grids && ctx.map && ctx.volumes) {
        ViewScore v = score_view(*ctx.grids, *ctx.map, *ctx.volumes, ctx.candidates[i], ctx.K, o_.utility);
        p.utility = v.utility;
        p.objects = std::move(v.objects);
      }
      p.rank_score = p.utility;
      if (ctx.camera_position) {
        p.travel_m = (ctx.candidates[i].translation() - *ctx.camera_position).norm();
        if (o_.travel_scale_m > 0.0) p.rank_score = p.utility * std::exp(-p.travel_m / o_.travel_scale_m);
      }
      all.push_back(std::move(p));
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const ViewProposal& a, const ViewProposal& b) { return a.rank_score > b.rank_score; });
    s.ranked = std::move(all);
    if (s.ranked.empty()) s.why = "no candidate views";
    return s;
  }

 private:
  StrategyOptions o_;
};
}  // namespace

std::unique_ptr<Strategy> make_object_strategy(const StrategyOptions& o) {
  return std::make_unique<ObjectStrategy>(o);
}


}  // namespace activemap::slam::nbv::detail
