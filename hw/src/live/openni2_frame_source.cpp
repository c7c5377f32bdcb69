#include "activemap/hw/live/openni2_frame_source.hpp"

#include <OpenNI.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <limits>
#include <thread>

#include "activemap/hw/live/live_frame_assembly.hpp"

namespace activemap::hw::live {

namespace {

using SteadyClock = std::chrono::steady_clock;

std::string oni_error() {
  std::string e = openni::OpenNI::getExtendedError();
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ' || e.back() == '\t')) e.pop_back();
  while (!e.empty() && (e.front() == '\n' || e.front() == ' ' || e.front() == '\t'))
    e.erase(e.begin());
  return e;
}

// One OpenNI2 initialisation, paired with its shutdown (OpenNI2 counts them: every
// initialize(), failed or not, takes one shutdown()).
class Runtime {
 public:
  Runtime() : status_(openni::OpenNI::initialize()) {
    if (status_ != openni::STATUS_OK) error_ = oni_error();
  }
  ~Runtime() { openni::OpenNI::shutdown(); }
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;
  bool ok() const { return status_ == openni::STATUS_OK; }
  std::string why() const {
    return "OpenNI2 did not start" + (error_.empty() ? std::string() : ": " + error_);
  }

 private:
  openni::Status status_;
  std::string error_;
};

DeviceInfo to_info(const openni::DeviceInfo& i) {
  DeviceInfo d;
  d.name = i.getName();
  d.vendor = i.getVendor();
  d.uri = i.getUri();
  d.usb_vendor_id = i.getUsbVendorId();
  d.usb_product_id = i.getUsbProductId();
  return d;
}

std::vector<DeviceInfo> enumerate() {
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  std::vector<DeviceInfo> out;
  for (int i = 0; i < list.getSize(); ++i) out.push_back(to_info(list[i]));
  return out;
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

double metres_per_unit(openni::PixelFormat f) {
  return f == openni::PIXEL_FORMAT_DEPTH_100_UM ? 1e-4 : 1e-3;
}

std::string mode_text(const openni::VideoMode& m) {
  return std::to_string(m.getResolutionX()) + "x" + std::to_string(m.getResolutionY()) + "@" +
         std::to_string(m.getFps());
}

// The supported mode nearest the wanted one among those of an accepted pixel format: the
// resolution first (and, for depth, the colour image's aspect ratio), then the rate.
std::optional<openni::VideoMode> nearest_mode(const openni::SensorInfo& sensor,
                                              const std::vector<openni::PixelFormat>& formats,
                                              int width, int height, int fps) {
  const auto& modes = sensor.getSupportedVideoModes();
  std::optional<openni::VideoMode> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i < modes.getSize(); ++i) {
    const openni::VideoMode& m = modes[i];
    const auto f = std::find(formats.begin(), formats.end(), m.getPixelFormat());
    if (f == formats.end()) continue;
    const bool same_aspect = static_cast<int64_t>(m.getResolutionX()) * height ==
                             static_cast<int64_t>(m.getResolutionY()) * width;
    const double cost =
        (same_aspect ? 0.0 : 1e9) +
        1e3 * (std::abs(m.getResolutionX() - width) + std::abs(m.getResolutionY() - height)) +
        std::abs(m.getFps() - fps) + static_cast<double>(f - formats.begin());
    if (cost < best_cost) {
      best_cost = cost;
      best = m;
    }
  }
  return best;
}

// Flags the device as gone when OpenNI2 reports it unplugged (called on OpenNI2's thread).
class DisconnectWatch final : public openni::OpenNI::DeviceDisconnectedListener {
 public:
  explicit DisconnectWatch(std::string uri) : uri_(std::move(uri)) {}
  void onDeviceDisconnected(const openni::DeviceInfo* info) override {
    if (info && uri_ == info->getUri()) gone_.store(true);
  }
  bool gone() const { return gone_.load(); }

 private:
  std::string uri_;
  std::atomic<bool> gone_{false};
};

// The last few images of one stream, oldest first, kept until they are paired: the two
// streams' images of one moment need not arrive one after the other (the next depth image
// may come before this colour image), so the newest of each would not always pair.
constexpr size_t kHeldPerStream = 3;
using Held = std::deque<openni::VideoFrameRef>;

// The newest colour image and the depth image nearest it in time whose device times differ
// by at most max_gap_us: their positions in the queues, or nullopt.
std::optional<std::pair<size_t, size_t>> best_pair(const Held& colour, const Held& depth,
                                                   double max_gap_us) {
  for (size_t ci = colour.size(); ci-- > 0;) {
    const double tc = static_cast<double>(colour[ci].getTimestamp());
    std::optional<size_t> best;
    double best_gap = max_gap_us;
    for (size_t di = 0; di < depth.size(); ++di) {
      const double gap = std::abs(static_cast<double>(depth[di].getTimestamp()) - tc);
      if (gap <= best_gap) {
        best_gap = gap;
        best = di;
      }
    }
    if (best) return std::make_pair(ci, *best);
  }
  return std::nullopt;
}

}  // namespace

DeviceList list_devices() {
  DeviceList out;
  Runtime runtime;
  if (!runtime.ok()) {
    out.note = runtime.why();
    return out;
  }
  out.devices = enumerate();
  return out;
}

struct OpenNi2FrameSource::Device {
  Runtime runtime;  // first in, last out
  OpenNi2Options options;
  openni::Device device;
  openni::VideoStream colour, depth;
  bool colour_started = false, depth_started = false;
  SteadyClock::time_point started_at{};
  std::unique_ptr<DisconnectWatch> watch;
  DeviceInfo info;
  slam::PinholeCamera K;
  double depth_unit_m = 1e-3;
  bool registered = false;
  std::vector<std::string> warnings;
  std::string mode;
  Held held_colour, held_depth;
  uint64_t position = 0;  // frames and bad frames given
  int frames = 0;
  int timeouts_in_row = 0;
  std::string end_reason;

  ~Device() {
    if (watch) openni::OpenNI::removeDeviceDisconnectedListener(watch.get());
    held_colour.clear();
    held_depth.clear();
    // OpenNI2's own test driver (Dummy) has two races, covered here at the cost of at most
    // a quarter of a second when a source closes: a frame thread that is stopped before
    // it has begun runs on (so streams stop no sooner than 100 ms after they started), and
    // a stopped thread runs to its next 33 ms tick (so streams are destroyed 150 ms after
    // they stopped).
    if (colour_started || depth_started)
      std::this_thread::sleep_until(started_at + std::chrono::milliseconds(100));
    if (colour_started) colour.stop();
    if (depth_started) depth.stop();
    if (colour_started || depth_started)
      std::this_thread::sleep_for(std::chrono::milliseconds(150));
    colour.destroy();
    depth.destroy();
    if (device.isValid()) device.close();
  }

  FrameRead end(std::string why) {
    end_reason = std::move(why);
    FrameRead r;
    r.kind = FrameRead::Kind::kEnd;
    r.index = position;
    r.why = end_reason;
    return r;
  }
  FrameRead bad(std::string why) {
    FrameRead r;
    r.kind = FrameRead::Kind::kBad;
    r.index = position++;
    r.why = std::move(why);
    return r;
  }

  Status open_streams();
};

Status OpenNi2FrameSource::Device::open_streams() {
  const openni::SensorInfo* colour_info = device.getSensorInfo(openni::SENSOR_COLOR);
  const openni::SensorInfo* depth_info = device.getSensorInfo(openni::SENSOR_DEPTH);
  if (!colour_info || !depth_info)
    return Status::bad_input("OpenNI2 device " + info.uri + " has no " +
                             (colour_info ? "depth" : "colour") + " camera");
  const auto colour_mode = nearest_mode(*colour_info, {openni::PIXEL_FORMAT_RGB888}, options.width,
                                        options.height, options.fps);
  if (!colour_mode)
    return Status::bad_input("OpenNI2 device " + info.uri + " has no RGB888 colour mode");
  const auto depth_mode = nearest_mode(
      *depth_info, {openni::PIXEL_FORMAT_DEPTH_1_MM, openni::PIXEL_FORMAT_DEPTH_100_UM},
      colour_mode->getResolutionX(), colour_mode->getResolutionY(), colour_mode->getFps());
  if (!depth_mode)
    return Status::bad_input("OpenNI2 device " + info.uri + " has no millimetre depth mode");

  if (colour.create(device, openni::SENSOR_COLOR) != openni::STATUS_OK)
    return Status::failure("OpenNI2 device " + info.uri + ": colour stream: " + oni_error());
  if (depth.create(device, openni::SENSOR_DEPTH) != openni::STATUS_OK)
    return Status::failure("OpenNI2 device " + info.uri + ": depth stream: " + oni_error());
  auto set_mode = [&](openni::VideoStream& s, const openni::VideoMode& m, const char* what) {
    const openni::VideoMode now = s.getVideoMode();
    const bool same = now.getResolutionX() == m.getResolutionX() &&
                      now.getResolutionY() == m.getResolutionY() && now.getFps() == m.getFps() &&
                      now.getPixelFormat() == m.getPixelFormat();
    if (!same && s.setVideoMode(m) != openni::STATUS_OK)
      warnings.push_back(std::string(what) + ": the device kept " + mode_text(s.getVideoMode()) +
                         " instead of " + mode_text(m));
  };
  set_mode(colour, *colour_mode, "colour");
  set_mode(depth, *depth_mode, "depth");
  // Unmirrored images, as a camera model expects (not every driver has the property).
  colour.setMirroringEnabled(false);
  depth.setMirroringEnabled(false);
  if (device.isImageRegistrationModeSupported(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR) &&
      device.setImageRegistrationMode(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR) ==
          openni::STATUS_OK) {
    registered = true;
  } else {
    warnings.push_back(
        "OpenNI2 device " + info.uri +
        " does not register depth to colour: depth is the depth camera's own view, a few cm beside "
        "the colour camera's");
  }
  if (device.setDepthColorSyncEnabled(true) != openni::STATUS_OK)
    warnings.push_back("OpenNI2 device " + info.uri +
                       " does not synchronise colour and depth: " + oni_error());
  const openni::VideoMode cm = colour.getVideoMode();
  depth_unit_m = metres_per_unit(depth.getVideoMode().getPixelFormat());
  mode = mode_text(cm);
  if (options.intrinsics) {
    K = *options.intrinsics;
    K.width = cm.getResolutionX();
    K.height = cm.getResolutionY();
  } else {
    auto fov_K = intrinsics_from_field_of_view(cm.getResolutionX(), cm.getResolutionY(),
                                               colour.getHorizontalFieldOfView(),
                                               colour.getVerticalFieldOfView());
    if (!fov_K)
      return Status::bad_input("OpenNI2 device " + info.uri + " reports no usable field of view (" +
                               fov_K.why() + "): give --intrinsics fx,fy,cx,cy");
    K = *fov_K;
  }
  // Started last, once nothing can refuse the device (the Dummy driver's frame threads
  // do not stop when stopped right after they start; ~Device waits for them).
  started_at = SteadyClock::now();
  if (colour.start() != openni::STATUS_OK)
    return Status::failure("OpenNI2 device " + info.uri +
                           ": colour stream does not start: " + oni_error());
  colour_started = true;
  if (depth.start() != openni::STATUS_OK)
    return Status::failure("OpenNI2 device " + info.uri +
                           ": depth stream does not start: " + oni_error());
  depth_started = true;
  return Status();
}

Result<std::unique_ptr<OpenNi2FrameSource>> OpenNi2FrameSource::open(
    const OpenNi2Options& options) {
  if (options.timeout_ms <= 0 || options.timeouts_to_end <= 0 || options.max_frames < 0 ||
      options.width <= 0 || options.height <= 0 || options.fps <= 0 ||
      !(options.max_pair_gap_s >= 0.0))
    return Status::bad_input(
        "OpenNI2 options: sizes, rates, timeouts and max_frames must be positive");
  auto d = std::make_unique<Device>();
  d->options = options;
  if (!d->runtime.ok())
    return Status::bad_input("no OpenNI2 device connected (" + d->runtime.why() + ")");
  std::string uri = options.device;
  if (uri.empty() || all_digits(uri)) {
    const std::vector<DeviceInfo> devices = enumerate();
    if (devices.empty()) return Status::bad_input("no OpenNI2 device connected");
    const size_t i = uri.empty() ? 0 : std::strtoul(uri.c_str(), nullptr, 10);
    if (i >= devices.size())
      return Status::bad_input("no OpenNI2 device " + uri + " (" + std::to_string(devices.size()) +
                               " connected, numbered from 0)");
    uri = devices[i].uri;
  }
  // A URI that is no connected device is still tried: OpenNI2 opens recordings (.oni) and
  // its test device ("Dummy") by URI too.
  if (d->device.open(uri.c_str()) != openni::STATUS_OK)
    return Status::bad_input("cannot open OpenNI2 device " + uri + ": " + oni_error());
  d->info = to_info(d->device.getDeviceInfo());
  if (d->info.uri.empty()) d->info.uri = uri;
  d->watch = std::make_unique<DisconnectWatch>(d->info.uri);
  openni::OpenNI::addDeviceDisconnectedListener(d->watch.get());
  if (const Status st = d->open_streams(); !st.ok()) return st;
  return std::unique_ptr<OpenNi2FrameSource>(new OpenNi2FrameSource(std::move(d)));
}

OpenNi2FrameSource::OpenNi2FrameSource(std::unique_ptr<Device> device) : d_(std::move(device)) {}
OpenNi2FrameSource::~OpenNi2FrameSource() = default;

std::string OpenNi2FrameSource::name() const {
  std::string who = d_->info.vendor;
  if (!d_->info.name.empty()) who += (who.empty() ? "" : " ") + d_->info.name;
  return "openni2:" + d_->info.uri + (who.empty() ? "" : " (" + who + ")") + " " + d_->mode +
         (d_->registered ? " registered" : " unregistered");
}

slam::PinholeCamera OpenNi2FrameSource::intrinsics() const { return d_->K; }
const DeviceInfo& OpenNi2FrameSource::device() const { return d_->info; }
bool OpenNi2FrameSource::registered() const { return d_->registered; }
const std::string& OpenNi2FrameSource::end_reason() const { return d_->end_reason; }
const std::vector<std::string>& OpenNi2FrameSource::warnings() const { return d_->warnings; }

FrameRead OpenNi2FrameSource::next() {
  Device& d = *d_;
  const OpenNi2Options& o = d.options;
  if (!d.end_reason.empty()) return d.end(d.end_reason);
  if (o.max_frames > 0 && d.frames >= o.max_frames)
    return d.end(std::to_string(d.frames) + " frames (max_frames)");
  const auto deadline = SteadyClock::now() + std::chrono::milliseconds(o.timeout_ms);
  openni::VideoStream* streams[2] = {&d.colour, &d.depth};
  constexpr int kSliceMs = 100;  // how often a stop request and an unplugged device are noticed
  while (true) {
    if (o.stop && o.stop->load()) return d.end("interrupted");
    if (d.watch->gone()) return d.end("device disconnected (" + d.info.uri + ")");
    const auto left_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - SteadyClock::now())
            .count();
    if (left_ms <= 0) break;
    int ready = -1;
    const openni::Status st = openni::OpenNI::waitForAnyStream(
        streams, 2, &ready, static_cast<int>(std::min<int64_t>(kSliceMs, left_ms)));
    if (st == openni::STATUS_TIME_OUT) continue;
    if (st != openni::STATUS_OK || ready < 0 || ready > 1) {
      // A failing wait returns at once: pause one slice so that it does not spin.
      std::this_thread::sleep_for(std::chrono::milliseconds(kSliceMs));
      continue;
    }
    Held& queue = ready == 0 ? d.held_colour : d.held_depth;
    openni::VideoFrameRef image;
    if (streams[ready]->readFrame(&image) != openni::STATUS_OK || !image.isValid()) continue;
    queue.push_back(image);
    if (queue.size() > kHeldPerStream) queue.pop_front();
    const auto pair = best_pair(d.held_colour, d.held_depth, o.max_pair_gap_s * 1e6);
    if (!pair) continue;  // not one moment yet: wait for the other stream's next image
    const openni::VideoFrameRef c = d.held_colour[pair->first];
    const openni::VideoFrameRef z = d.held_depth[pair->second];
    // These and everything older are used up.
    d.held_colour.erase(d.held_colour.begin(),
                        d.held_colour.begin() + static_cast<std::ptrdiff_t>(pair->first) + 1);
    d.held_depth.erase(d.held_depth.begin(),
                       d.held_depth.begin() + static_cast<std::ptrdiff_t>(pair->second) + 1);
    ColourImageView colour_view{static_cast<const uint8_t*>(c.getData()), c.getWidth(),
                                c.getHeight(), c.getStrideInBytes(), c.getTimestamp()};
    DepthImageView depth_view{static_cast<const uint16_t*>(z.getData()),
                              z.getWidth(),
                              z.getHeight(),
                              z.getStrideInBytes(),
                              d.depth_unit_m,
                              z.getTimestamp()};
    auto frame = assemble_live_frame(colour_view, depth_view, d.K, o.distortion, d.position);
    d.timeouts_in_row = 0;
    if (!frame) return d.bad(frame.why());
    FrameRead r;
    r.kind = FrameRead::Kind::kFrame;
    r.index = d.position++;
    r.frame = std::move(*frame);
    ++d.frames;
    return r;
  }
  if (++d.timeouts_in_row >= o.timeouts_to_end)
    return d.end("no frame from " + d.info.uri + " for " + std::to_string(d.timeouts_in_row) +
                 " x " + std::to_string(o.timeout_ms) + " ms");
  return d.bad("no frame within " + std::to_string(o.timeout_ms) + " ms");
}

}  // namespace activemap::hw::live
