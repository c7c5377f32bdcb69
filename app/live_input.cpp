#include "live_input.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>

#include "activemap/hw/live/openni2_frame_source.hpp"
#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "commands.hpp"

namespace activemap::app {

namespace {

std::atomic<bool> g_interrupted{false};  // lock-free: set from the signal handler

extern "C" void on_interrupt(int) {
  g_interrupted.store(true);
  static const char kNote[] =
      "\nactivemap: interrupted: stopping the camera (Ctrl-C again to abort)\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kNote, sizeof kNote - 1);
}

// SIGINT -> g_interrupted while it lives (SA_RESETHAND: the next SIGINT is the default one).
class InterruptToStop {
 public:
  InterruptToStop() {
    g_interrupted.store(false);
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    installed_ = sigaction(SIGINT, &sa, &previous_) == 0;
  }
  ~InterruptToStop() {
    if (installed_) sigaction(SIGINT, &previous_, nullptr);
  }
  InterruptToStop(const InterruptToStop&) = delete;
  InterruptToStop& operator=(const InterruptToStop&) = delete;

 private:
  struct sigaction previous_ {};
  bool installed_ = false;
};

// The camera with Ctrl-C as its stop; logs why it ended.
class InterruptibleLiveSource final : public hw::FrameSource {
 public:
  explicit InterruptibleLiveSource(std::unique_ptr<hw::live::OpenNi2FrameSource> camera)
      : camera_(std::move(camera)) {}
  std::string name() const override { return camera_->name(); }
  slam::PinholeCamera intrinsics() const override { return camera_->intrinsics(); }
  hw::FrameRead next() override {
    hw::FrameRead r = camera_->next();
    if (r.kind == hw::FrameRead::Kind::kFrame) ++frames_;
    if (r.kind == hw::FrameRead::Kind::kEnd && !logged_end_) {
      logged_end_ = true;
      spdlog::info("live camera stopped after {} frames: {}", frames_, r.why);
    }
    return r;
  }

 private:
  InterruptToStop interrupt_;  // before the camera: installed while it runs
  std::unique_ptr<hw::live::OpenNi2FrameSource> camera_;
  int frames_ = 0;
  bool logged_end_ = false;
};

}  // namespace

std::unique_ptr<hw::FrameSource> open_live_source_for_command(const std::string& command,
                                                              const std::string& device,
                                                              const std::string& intrinsics,
                                                              int max_frames, int* rc) {
  hw::live::OpenNi2Options opt;
  opt.device = device;
  opt.max_frames = max_frames;
  opt.stop = &g_interrupted;
  if (!intrinsics.empty()) {
    std::string error;
    const auto in = hw::replay::intrinsics_from_option(intrinsics, &error);
    if (!in) {
      std::fprintf(stderr, "activemap %s: --intrinsics: %s\n", command.c_str(), error.c_str());
      *rc = kExitBadInput;
      return nullptr;
    }
    opt.intrinsics = in->K;
    opt.distortion = in->distortion;
  }
  auto camera = hw::live::OpenNi2FrameSource::open(opt);
  if (!camera) {
    const std::string& why = camera.why();
    const bool which_device =
        why.starts_with("no OpenNI2 device") || why.starts_with("cannot open OpenNI2 device");
    const std::string option = device.empty() ? "--live" : "--live " + device;
    std::fprintf(stderr, "activemap %s: %s: %s%s\n", command.c_str(), option.c_str(), why.c_str(),
                 which_device ? " (activemap devices lists them)" : "");
    *rc = exit_code(camera.status());
    return nullptr;
  }
  for (const auto& w : (*camera)->warnings()) spdlog::warn("{}", w);
  const slam::PinholeCamera K = (*camera)->intrinsics();
  spdlog::info(
      "live camera {}: intrinsics fx {:.1f} fy {:.1f} cx {:.1f} cy {:.1f} ({}); Ctrl-C ends the "
      "run",
      (*camera)->name(), K.fx, K.fy, K.cx, K.cy,
      intrinsics.empty() ? "from the field of view" : intrinsics);
  return std::make_unique<InterruptibleLiveSource>(std::move(*camera));
}

bool live_poses_ok(const std::string& command, const std::string& poses) {
  if (poses.empty() || poses == "tracked") return true;
  std::fprintf(stderr,
               "activemap %s: --poses %s: a live camera has no arm and no ground truth; use "
               "--poses tracked\n",
               command.c_str(), poses.c_str());
  return false;
}

}  // namespace activemap::app
