#pragma once
// Robust faces of a fitted cuboid (beyond SPEC 2.5/2.6). The scale term of the joint
// optimisation pushes a face out for every point beyond it and never pulls it in, so a
// face seen through depth noise ends up at the outermost points, about 2-3 sigma (2-4 mm)
// beyond the true face: over the paper scenes the boxes came out 2.4 mm too tall and their
// centres 1-2 mm towards the camera. Here each face of the five that can be seen (not the
// bottom, which stands on the table) whose points sample it well moves to the median of
// those points: the points within `band_m` of the face plane whose other two coordinates
// lie inside the inner `inner_fraction` of the face (the edges belong to two faces).
// Faces with fewer than `min_points` such points keep their place.
#include <Eigen/Core>
#include <vector>

#include "activemap/slam/objects/oriented_box.hpp"

namespace activemap::slam::objects {

struct RobustFacesOptions {
  double band_m = 0.01;         // points this close to a face plane (either side) are its own, m
  double inner_fraction = 0.7;  // ... when inside this fraction of the face's half sizes
  int min_points = 20;          // a face moves only with this many points
  double max_shift_m = 0.01;    // and by at most this much, m (a larger move is not noise)
  double min_half_extent_m = 0.003;
};

struct RobustFacesResult {
  OrientedBox box;
  int faces_moved = 0;  // of the five (+x, -x, +y, -y, +z)
};

// `box` table-aligned (its z axis the table normal); points in the world, m.
RobustFacesResult robust_cuboid_faces(const OrientedBox& box,
                                      const std::vector<Eigen::Vector3d>& points_world,
                                      const RobustFacesOptions& options = {});

}  // namespace activemap::slam::objects
