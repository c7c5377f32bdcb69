// URDF files (hw::arm::build_arm_description through urdfdom and KDL): an arm chain to the
// MICO's tip link, or ArmError.
#include <cstdint>
#include <string>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/arm/urdf_chain_builder.hpp"
#include "fuzz_temp_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = activemap::fuzz::write_temp("robot.urdf", data, size);
  try {
    (void)activemap::hw::arm::build_arm_description(file, "", activemap::hw::arm::kMicoTipLink);
  } catch (const activemap::hw::arm::ArmError&) {
  }
  return 0;
}
