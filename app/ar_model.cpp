#include "ar_model.hpp"

#include <algorithm>
#include <stdexcept>

namespace activemap::app {

ArModel make_ar_model(render::GltfModel gltf, double size_m) {
  if (!(size_m > 0.0)) throw std::invalid_argument("the model size must be > 0 m");
  ArModel m;
  // glTF +y up -> world +z up: rotate +90 degrees about x, (x, y, z) -> (x, -z, y).
  Eigen::Matrix4f R = Eigen::Matrix4f::Identity();
  R.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  Eigen::AlignedBox3f b;
  for (int c = 0; c < 8; ++c)
    b.extend(R.topLeftCorner<3, 3>() * gltf.bounds.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)));
  const float longest = std::max(b.sizes().x(), b.sizes().y());
  if (!(longest > 0.0f)) throw std::invalid_argument(gltf.file.string() + ": the model has no horizontal extent");
  const float s = static_cast<float>(size_m) / longest;
  Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
  T.topLeftCorner<3, 3>() = s * R.topLeftCorner<3, 3>();
  const Eigen::Vector3f bottom_centre(b.center().x(), b.center().y(), b.min().z());
  T.block<3, 1>(0, 3) = -s * bottom_centre;
  m.T_body_gltf = T;
  m.size_m = (s * b.sizes()).cast<double>();
  const std::vector<Eigen::Vector3f> pts = gltf.positions();
  const size_t stride = std::max<size_t>(1, pts.size() / 4000);
  for (size_t i = 0; i < pts.size(); i += stride)
    m.hull_points_m.push_back((T * pts[i].homogeneous()).head<3>().cast<double>());
  m.gltf = std::move(gltf);
  return m;
}

}  // namespace activemap::app
