#pragma once
// A live RGB-D camera through OpenNI2 (PrimeSense Carmine, Asus Xtion, Kinect 1 through
// its OpenNI2 driver, Orbbec Astra) as an hw::FrameSource (docs/tracking.md, "A live
// camera"): colour and depth streams of one device, depth registered to colour by the
// device (IMAGE_REGISTRATION_DEPTH_TO_COLOR) and synchronised with it, frames assembled by
// hw/live/live_frame_assembly.hpp. The OpenNI2 C++ API is used directly, not PCL's
// OpenNI2Grabber: libpcl_io links VTK (and OpenNI 1), which the project keeps out of the
// build. Nothing outside hw/src/live/ includes OpenNI.h.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/frame_source.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::hw::live {

// A connected device as OpenNI2 lists it.
struct DeviceInfo {
  std::string name;    // "PS1080", "Astra", ...
  std::string vendor;  // "PrimeSense", "Orbbec", ...
  std::string uri;     // what `--live URI` opens, e.g. "1d27/0601@1/5"
  uint16_t usb_vendor_id = 0;
  uint16_t usb_product_id = 0;
};

// What OpenNI2 sees. `devices` is empty without a device; then `note` says why when
// OpenNI2 itself could not start (no drivers found, ...), else it is empty.
struct DeviceList {
  std::vector<DeviceInfo> devices;
  std::string note;
};
DeviceList list_devices();

struct OpenNi2Options {
  // "" = the first device; a number = that device of list_devices() (0-based); else a URI.
  std::string device;
  // The wanted mode of both streams; the nearest the device offers is taken (the same
  // resolution for depth as for colour where it has one).
  int width = 640;
  int height = 480;
  int fps = 30;
  // next() waits this long for a frame (a bad frame "no frame within N ms" then) ...
  int timeout_ms = 2000;
  // ... and after this many such waits in a row ends the source.
  int timeouts_to_end = 5;
  // A frame is the newest colour image with the depth image nearest it in time (of the
  // last 3 of each stream) when their device times differ by at most this (s); older
  // images are dropped.
  double max_pair_gap_s = 0.020;
  // End after this many frames (0: until stopped).
  int max_frames = 0;
  // Intrinsics of the colour image instead of those from the device's field of view (fx,
  // fy, cx, cy at the stream's resolution; width and height are the stream's).
  std::optional<slam::PinholeCamera> intrinsics;
  std::array<double, 5> distortion{0, 0, 0, 0, 0};
  // Set (e.g. by a SIGINT handler) to end the source: next() returns kEnd "interrupted"
  // within about 100 ms. Not owned; may be null.
  const std::atomic<bool>* stop = nullptr;
};

class OpenNi2FrameSource final : public FrameSource {
 public:
  // Bad input "no OpenNI2 device connected" / "no OpenNI2 device N (M connected)" / "cannot
  // open URI: ..." / a device without colour or depth; a failure when a stream does not
  // start. Never blocks longer than the driver's open.
  static Result<std::unique_ptr<OpenNi2FrameSource>> open(const OpenNi2Options& options);
  ~OpenNi2FrameSource() override;
  OpenNi2FrameSource(const OpenNi2FrameSource&) = delete;
  OpenNi2FrameSource& operator=(const OpenNi2FrameSource&) = delete;

  // "openni2:URI (vendor name) WxH@fps registered"
  std::string name() const override;
  slam::PinholeCamera intrinsics() const override;
  // The next colour + depth pair: kFrame; kBad when none came within timeout_ms or the
  // pair could not be assembled; kEnd "interrupted", "device disconnected", "N frames
  // (max_frames)" or after timeouts_to_end timeouts.
  FrameRead next() override;

  const DeviceInfo& device() const;
  // Whether the device registers depth to colour (when not, depth is the depth camera's
  // own view, a few cm beside the colour camera's; the warnings say so).
  bool registered() const;
  // Why the source ended (empty while it has not).
  const std::string& end_reason() const;
  // What was not as asked (no registration, another mode than the wanted one, ...).
  const std::vector<std::string>& warnings() const;

 private:
  struct Device;
  explicit OpenNi2FrameSource(std::unique_ptr<Device> device);
  std::unique_ptr<Device> d_;
};

}  // namespace activemap::hw::live
