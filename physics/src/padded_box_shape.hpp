#pragma once
// A btBoxShape whose bounding box is padded by gContactBreakingThreshold.
//
// A compound tests a child against the other body only where their bounding boxes
// overlap, so a plain child box gets no speculative contact before it touches (the world
// keeps contacts from gContactBreakingThreshold apart, see world.cpp) and a fast box sinks
// in for a step. The bounding box is only used for culling, so padding it is safe.
#include <btBulletCollisionCommon.h>

#include <memory>

namespace activemap::physics {

std::unique_ptr<btBoxShape> make_padded_box_shape(const btVector3& half_extents);

}  // namespace activemap::physics
