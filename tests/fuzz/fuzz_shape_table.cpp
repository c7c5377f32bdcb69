// The class-to-shape table (slam::objects::ShapeTable::parse): a table or file:line error.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "activemap/slam/objects/shape_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  const auto table = activemap::slam::objects::ShapeTable::parse(text, "shapes.yaml", &error);
  if (!table && error.rfind("shapes.yaml:", 0) != 0) std::abort();
  return 0;
}
