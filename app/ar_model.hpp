#pragma once
// A glTF model made ready for the AR desk: turned from glTF's +y up to the world's +z up,
// scaled to a given size and moved so that its body frame sits at the centre of its
// footprint on its bottom face; plus the points of its collision hull in that frame.
#include <Eigen/Geometry>
#include <vector>

#include "activemap/render/gltf_model.hpp"

namespace activemap::app {

struct ArModel {
  render::GltfModel gltf;
  Eigen::Matrix4f T_body_gltf = Eigen::Matrix4f::Identity();  // body frame <- file frame
  std::vector<Eigen::Vector3d> hull_points_m;                 // body frame, at most ~4000
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();           // body-frame bounding box
};

// size_m: the longest horizontal extent after scaling (> 0). Throws render::RenderError
// (from the loader) or std::invalid_argument.
ArModel make_ar_model(render::GltfModel gltf, double size_m);

}  // namespace activemap::app
