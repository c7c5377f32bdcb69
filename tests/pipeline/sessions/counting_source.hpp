#pragma once
// A frame source around another that counts what was asked of it, can turn chosen frames
// bad (as a corrupt image would be) or give them 16-bit millimetre depth (as a camera driver
// does before conversion), and can stop after a number of frames (as a camera can).
#include <set>

#include "activemap/hw/frame_source.hpp"

namespace activemap::pipeline::test {

class CountingSource final : public hw::FrameSource {
 public:
  explicit CountingSource(hw::FrameSource& inner, std::set<uint64_t> bad = {}, std::set<uint64_t> millimetres = {},
                          int stop_after = -1)
      : inner_(inner), bad_(std::move(bad)), millimetres_(std::move(millimetres)), stop_after_(stop_after) {}
  std::string name() const override { return "counting " + inner_.name(); }
  slam::PinholeCamera intrinsics() const override { return inner_.intrinsics(); }
  hw::FrameRead next() override {
    ++nexts;
    if (stop_after_ >= 0 && nexts > stop_after_) {
      hw::FrameRead end;
      end.why = "unplugged (test)";
      return end;
    }
    hw::FrameRead r = inner_.next();
    if (r.ok() && bad_.count(r.index)) {
      r.kind = hw::FrameRead::Kind::kBad;
      r.why = "a corrupt image (test)";
    }
    if (r.ok() && millimetres_.count(r.index)) r.frame.depth.convertTo(r.frame.depth, CV_16U, 1000.0);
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
  std::set<uint64_t> bad_, millimetres_;
  int stop_after_;
};

}  // namespace activemap::pipeline::test
