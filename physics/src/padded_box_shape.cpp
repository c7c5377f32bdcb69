// Deriving from btBoxShape instantiates its inline virtuals here, where GCC 12 reports a
// false -Wmaybe-uninitialized inside Bullet's btBoxShape::getPlane; physics/CMakeLists.txt
// turns that one warning off for this file only.
#include "padded_box_shape.hpp"

namespace activemap::physics {
namespace {

class PaddedBoxShape : public btBoxShape {
 public:
  using btBoxShape::btBoxShape;
  void getAabb(const btTransform& t, btVector3& aabb_min, btVector3& aabb_max) const override {
    btBoxShape::getAabb(t, aabb_min, aabb_max);
    const btVector3 pad(gContactBreakingThreshold, gContactBreakingThreshold, gContactBreakingThreshold);
    aabb_min -= pad;
    aabb_max += pad;
  }
};

}  // namespace

std::unique_ptr<btBoxShape> make_padded_box_shape(const btVector3& half_extents) {
  return std::make_unique<PaddedBoxShape>(half_extents);
}

}  // namespace activemap::physics
