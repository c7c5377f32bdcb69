#pragma once
// A hollow cup for the grasp contact world (issue 8, placement): a compound of a bottom disc
// and box wall segments round the true cylinder's axis, so that a block dropped in stays
// inside. The compound owns its children. Frame: the cylinder's centre, axis z (as
// btCylinderShapeZ). Units: metres.
#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include <memory>
#include <vector>

namespace activemap::physics {

struct HollowCupSize {
  double diameter_m = 0.08;  // outer
  double height_m = 0.10;    // bottom to rim
  double wall_m = 0.006;     // wall thickness
  double bottom_m = 0.008;   // bottom disc thickness
  int segments = 20;         // wall boxes round the axis
};

class HollowCupShape : public btCompoundShape {
 public:
  // Throws std::invalid_argument unless 0 < wall < radius, 0 < bottom < height, segments >= 8.
  HollowCupShape(const HollowCupSize& size, double child_margin_m);
  ~HollowCupShape() override = default;

 private:
  std::vector<std::unique_ptr<btCollisionShape>> children_;
};

}  // namespace activemap::physics
