// activemap devices: the OpenNI2 RGB-D cameras connected (what `--live N` or `--live URI`
// opens): index, vendor and name, URI, USB ids; "no device" when none is (exit 0 either
// way; why OpenNI2 found none, when it could not start, goes to the log).
#include <spdlog/spdlog.h>

#include <cstdio>

#include "activemap/hw/live/openni2_frame_source.hpp"
#include "commands.hpp"

namespace activemap::app {

int run_devices() {
  const hw::live::DeviceList list = hw::live::list_devices();
  if (!list.note.empty()) spdlog::warn("{}", list.note);
  if (list.devices.empty()) {
    std::printf("no device\n");
    return kExitOk;
  }
  for (size_t i = 0; i < list.devices.size(); ++i) {
    const auto& d = list.devices[i];
    std::printf("%zu  %s %s  uri %s  usb %04x:%04x\n", i, d.vendor.c_str(), d.name.c_str(),
                d.uri.c_str(), d.usb_vendor_id, d.usb_product_id);
  }
  return kExitOk;
}

}  // namespace activemap::app
