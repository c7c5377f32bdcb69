#pragma once
// Occlusion by the map's solids (SPEC 3/4: "against the other cubes", the z-buffer of the
// cube faces): exact ray-solid intersection of the ray from the camera centre to a cell
// with every other cuboid / upright cylinder of the map, culled by each solid's image box
// and nearest depth. Private to slam/completeness.
#include <Eigen/Core>
#include <vector>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::slam::completeness {

struct SolidInView {
  int object_id = 0;
  bool cylinder = false;
  Eigen::Matrix3d R_oc;   // object <- camera rotation
  Eigen::Vector3d eye_o;  // camera centre in the object frame
  Eigen::Vector3d half;   // half extents; cylinder (r, r, h/2)
  // Culling: the image box of the solid's bounding corners and their nearest depth.
  double u0 = 0, v0 = 0, u1 = 0, v1 = 0, min_depth = 0;
  bool use_box = false;  // false when a corner lies behind the camera
};

// Parameters t0 <= t1 where the line o + t d enters and leaves the solid (object frame);
// false when it misses.
bool ray_solid_interval(const SolidInView& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t0,
                        double* t1);

class SolidSet {
 public:
  SolidSet(const ObjectMap& map, const Isometry3& T_camera_world, const PinholeCamera& K);
  // True when a solid other than `skip_id` lies on the segment from the camera centre to
  // the cell at p_c (camera frame, pixel uv) more than `tolerance_m` before the cell.
  bool occluded(const Eigen::Vector3d& p_c, const Eigen::Vector2d& uv, int skip_id, double tolerance_m) const;
  const std::vector<SolidInView>& solids() const { return solids_; }

 private:
  std::vector<SolidInView> solids_;
};

// The image box (px, clipped to the image) of a valid object's solid seen from the
// camera: of its 8 corners (cuboid) or 2 x 24 rim points (cylinder) in front of the
// camera. False when none is in front or the clipped box is empty.
bool solid_image_box(const MapObject& object, const Isometry3& T_camera_world, const PinholeCamera& K, double* x1,
                     double* y1, double* x2, double* y2);

}  // namespace activemap::slam::completeness
