#pragma once
// The strategies of strategy.hpp, one file each (private to slam/nbv).
#include <memory>

#include "activemap/slam/nbv/strategy.hpp"

namespace activemap::slam::nbv::detail {

// True (and s says why) once the step budget is spent.
inline bool budget_spent(const StrategyContext& ctx, int max_steps, StrategyStep* s) {
  if (ctx.step < max_steps) return false;
  s->stop = true;
  s->why = "step budget spent";
  return true;
}

std::unique_ptr<Strategy> make_init_strategy(const StrategyOptions& o);
std::unique_ptr<Strategy> make_random_strategy(const StrategyOptions& o);
std::unique_ptr<Strategy> make_coverage_strategy(const StrategyOptions& o);
std::unique_ptr<Strategy> make_object_strategy(const StrategyOptions& o);

}  // namespace activemap::slam::nbv::detail
