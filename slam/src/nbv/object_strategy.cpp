// `object`: the object-driven NBV (SPEC 4): every candidate scored by the utility f, best
// first (optionally discounted by the camera's travel to it, and with open leads first,
// see strategy.hpp); stops when s(x) = 0 for every object of the map and no lead is left
// to follow (and, with the desk survey, the desk is surveyed), or when the budget is spent.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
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
    // The leads still worth a step.
    std::vector<const ViewLead*> leads;
    if (o_.follow_leads)
      for (const ViewLead& l : ctx.leads)
        if (lead_claims_[l.id] < o_.lead_steps) leads.push_back(&l);
    const DeskSurvey* survey = o_.survey_weight > 0.0 ? ctx.survey : nullptr;
    bool surveyed = !survey || survey->remaining() <= o_.survey_done;
    const bool objects_certain =
        ctx.grids && ctx.map && ctx.volumes && exploration_done(*ctx.grids, *ctx.map, *ctx.volumes, o_.utility);
    bool certain = surveyed && objects_certain;
    std::string why_certain = o_.follow_leads && !ctx.leads.empty()
                                  ? "every object is certain (s(x) = 0 for all) and no open lead is left to follow"
                                  : "every object is certain (s(x) = 0 for all)";
    if (survey) why_certain += " and the desk is surveyed";
    if (certain && leads.empty()) {  // nothing to score
      s.stop = true;
      s.why = why_certain;
      return s;
    }
    std::vector<ViewProposal> all;
    size_t most_leads = 0;
    double most_survey_gain = 0.0;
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
      if (survey) {
        p.survey_gain = survey->gain(ctx.candidates[i], ctx.K);
        p.rank_score += o_.survey_weight * std::numbers::ln2 * p.survey_gain;
        most_survey_gain = std::max(most_survey_gain, p.survey_gain);
      }
      if (ctx.camera_position) {
        p.travel_m = (ctx.candidates[i].translation() - *ctx.camera_position).norm();
        if (o_.travel_scale_m > 0.0) p.rank_score *= std::exp(-p.travel_m / o_.travel_scale_m);
      }
      for (const ViewLead* l : leads)
        if (view_takes_in_lead(*l, ctx.candidates[i], ctx.K, o_.lead_view)) p.leads.push_back(l->id);
      most_leads = std::max(most_leads, p.leads.size());
      all.push_back(std::move(p));
    }
    // No candidate that would still rule out a whole cell: the survey is as done as it gets.
    if (!surveyed && most_survey_gain < 1.0) surveyed = true, certain = objects_certain;
    if (certain && most_leads == 0) {  // no candidate takes in a lead still worth a step
      s.stop = true;
      s.why = why_certain;
      return s;
    }
    // Leads first (most taken in), then the rank score, then the shorter move.
    std::stable_sort(all.begin(), all.end(), [](const ViewProposal& a, const ViewProposal& b) {
      if (a.leads.size() != b.leads.size()) return a.leads.size() > b.leads.size();
      if (a.rank_score != b.rank_score) return a.rank_score > b.rank_score;
      return a.travel_m < b.travel_m;
    });
    if (!all.empty())
      for (int id : all.front().leads) ++lead_claims_[id];
    s.ranked = std::move(all);
    if (s.ranked.empty()) s.why = "no candidate views";
    return s;
  }

 private:
  StrategyOptions o_;
  std::map<int, int> lead_claims_;  // lead id -> NBV steps whose best view took it in
};
}  // namespace

std::unique_ptr<Strategy> make_object_strategy(const StrategyOptions& o) {
  return std::make_unique<ObjectStrategy>(o);
}

}  // namespace activemap::slam::nbv::detail
