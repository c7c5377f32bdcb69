#pragma once
// A frame source around another that counts what was asked of it and can turn chosen
// frames bad (as a corrupt image would be), for the session tests.
#include <set>

#include "activemap/hw/frame_source.hpp"

namespace activemap::pipeline::test {

class CountingSource final : public hw::FrameSource {
 public:
  explicit CountingSource(hw::FrameSource& inner, std::set<uint64_t> bad = {}) : inner_(inner), bad_(std::move(bad)) {}
  std::string name() const override { return "counting " + inner_.name(); }
  slam::PinholeCamera intrinsics() const override { return inner_.intrinsics(); }
  hw::FrameRead next() override {
    ++nexts;
    hw::FrameRead r = inner_.next();
    if (r.ok() && bad_.count(r.index)) {
      r.kind = hw::FrameRead::Kind::kBad;
      r.why = "a corrupt image (test)";
    }
    return r;
  }
  bool skip() override {
    ++skips;
    return inner_.skip();
  }
  std::optional<size_t> size() const override { return inner_.size(); }
  int nexts = 0, skips = 0;

 private:
  hw::FrameSource& inner_;
  std::set<uint64_t> bad_;
};

}  // namespace activemap::pipeline::test
