// Labelled PCD clouds (hw::replay::parse_labelled_pcd): a cloud with one label per point,
// or an error.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "activemap/hw/replay/labelled_pcd_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::string error;
  const auto cloud = activemap::hw::replay::parse_labelled_pcd(bytes, "fuzz.pcd", &error);
  if (cloud && (cloud->labels.size() != cloud->points.size() || cloud->finite_count() == 0)) std::abort();
  if (!cloud && error.empty()) std::abort();
  return 0;
}
