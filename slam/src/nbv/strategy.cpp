#include "activemap/slam/nbv/strategy.hpp"

#include "strategies.hpp"

namespace activemap::slam::nbv {

const std::vector<std::string>& strategy_names() {
  static const std::vector<std::string> names{"init", "random", "coverage", "object"};
  return names;
}

std::unique_ptr<Strategy> make_strategy(const std::string& name, const StrategyOptions& options) {
  if (name == "init") return detail::make_init_strategy(options);
  if (name == "random") return detail::make_random_strategy(options);
  if (name == "coverage") return detail::make_coverage_strategy(options);
  if (name == "object") return detail::make_object_strategy(options);
  return nullptr;
}

}  // namespace activemap::slam::nbv
