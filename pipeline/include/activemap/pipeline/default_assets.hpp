#pragma once
// The project's own files a session is built with.
#include "activemap/slam/objects/shape_table.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::pipeline {

// The class-to-shape table the mapper fits by: assets/shapes.yaml (the asset folder is
// $ACTIVEMAP_ASSETS when set). A failure names the file and line.
Result<slam::objects::ShapeTable> default_shape_table();

}  // namespace activemap::pipeline
