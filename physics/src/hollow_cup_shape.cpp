#include "hollow_cup_shape.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>

#include <cmath>
#include <stdexcept>

namespace activemap::physics {

HollowCupShape::HollowCupShape(const HollowCupSize& s, double child_margin_m) : btCompoundShape(false) {
  const double r = 0.5 * s.diameter_m;
  if (!(s.wall_m > 0.0 && s.wall_m < r && s.bottom_m > 0.0 && s.bottom_m < s.height_m && s.segments >= 8 &&
        child_margin_m >= 0.0))
    throw std::invalid_argument("hollow cup: needs 0 < wall < radius, 0 < bottom < height and >= 8 segments");
  const double half_h = 0.5 * s.height_m;
  // The bottom disc, at the cylinder's bottom.
  auto bottom = std::make_unique<btCylinderShapeZ>(btVector3(r, r, 0.5 * s.bottom_m));
  bottom->setMargin(child_margin_m);
  addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -half_h + 0.5 * s.bottom_m)), bottom.get());
  children_.push_back(std::move(bottom));
  // The walls: boxes tangent to the circle at the wall's mid radius, long enough to meet
  // their neighbours at the outer face, from the bottom disc's top to the rim.
  const double mid_r = r - 0.5 * s.wall_m;
  const double step = 2.0 * M_PI / s.segments;
  const double half_len = r * std::tan(0.5 * step);
  const double wall_h = s.height_m - s.bottom_m;
  for (int k = 0; k < s.segments; ++k) {
    const double a = k * step;
    auto wall = std::make_unique<btBoxShape>(btVector3(0.5 * s.wall_m, half_len, 0.5 * wall_h));
    wall->setMargin(child_margin_m);
    const btTransform T(btQuaternion(btVector3(0, 0, 1), a),
                        btVector3(mid_r * std::cos(a), mid_r * std::sin(a), -half_h + s.bottom_m + 0.5 * wall_h));
    addChildShape(T, wall.get());
    children_.push_back(std::move(wall));
  }
}

}  // namespace activemap::physics
