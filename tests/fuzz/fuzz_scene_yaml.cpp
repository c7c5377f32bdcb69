// Scene files (hw::sim::load_scene): errors are reported, never thrown.
#include <cstdint>
#include <cstdlib>

#include "activemap/hw/sim/scene_loader.hpp"
#include "fuzz_temp_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = activemap::fuzz::write_temp("scene.yaml", data, size);
  const auto r = activemap::hw::sim::load_scene(file);
  if (r.scene.has_value() == !r.errors.empty()) std::abort();  // a scene xor errors
  return 0;
}
