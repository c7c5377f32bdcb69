// `init`: the four init views only (the app visits them before any strategy step).
#include "strategies.hpp"

namespace activemap::slam::nbv::detail {
namespace {
class InitStrategy final : public Strategy {
 public:
  std::string name() const override { return "init"; }
  bool uses_candidates() const override { return false; }
  StrategyStep propose(const StrategyContext&) override {
    StrategyStep s;
    s.stop = true;
    s.why = "the init strategy has no NBV steps";
    return s;
  }
};
}  // namespace

std::unique_ptr<Strategy> make_init_strategy(const StrategyOptions&) { return std::make_unique<InitStrategy>(); }

}  // namespace activemap::slam::nbv::detail
