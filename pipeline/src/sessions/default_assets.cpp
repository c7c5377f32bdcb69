#include "activemap/pipeline/default_assets.hpp"

#include "activemap/hw/asset_paths.hpp"

namespace activemap::pipeline {

Result<slam::objects::ShapeTable> default_shape_table() {
  std::string error;
  auto shapes = slam::objects::ShapeTable::load((hw::asset_root() / "shapes.yaml").string(), &error);
  if (!shapes) return Status::failure(error);
  return std::move(*shapes);
}

}  // namespace activemap::pipeline
