#include "map_object_shape.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "bullet_eigen.hpp"

namespace activemap::physics {

std::unique_ptr<btCollisionShape> map_object_shape(const slam::MapObject& o, double margin_m) {
  if (!slam::valid_object(o))
    throw std::invalid_argument("map object " + std::to_string(o.id) +
                                ": not a valid solid (non-finite number or half extent <= 0)");
  const double margin = std::min(margin_m, 0.25 * o.half_extents.minCoeff());
  std::unique_ptr<btConvexInternalShape> shape;
  switch (o.shape) {
    case slam::ObjectShape::cuboid:
      shape = std::make_unique<btBoxShape>(to_bt(o.half_extents));
      break;
    case slam::ObjectShape::cylinder: {
      const double r = o.radius();
      shape = std::make_unique<btCylinderShapeZ>(btVector3(r, r, o.half_height()));
      break;
    }
    default:
      throw std::invalid_argument("map object " + std::to_string(o.id) + ": unknown shape");
  }
  shape->setMargin(margin);  // box and cylinder keep their outer size
  return shape;
}

}  // namespace activemap::physics
