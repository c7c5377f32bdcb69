#pragma once
// One object's surface grid (SPEC 3): cells on the five faces of a cuboid (no bottom) or
// on the top disc and unrolled side of a cylinder, about `cell_m` square, with their
// centres and outward normals in the world frame and their log-odds. Private to
// slam/completeness.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "activemap/slam/map/object_map.hpp"

namespace activemap::slam::completeness {

enum class FaceKind : uint8_t { top = 0, side = 1 };

struct SurfaceCell {
  Eigen::Vector3d position;  // centre, world, m
  Eigen::Vector3d normal;    // outward unit normal, world
  float log_odds = 0.0f;
  float entropy = 0.69314718f;  // H(p(log_odds)), cached
  FaceKind kind = FaceKind::top;
};

struct SurfaceGrid {
  int object_id = 0;
  // The solid the cells were laid on (to detect a change of the map's object).
  ObjectShape shape = ObjectShape::cuboid;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
  std::vector<SurfaceCell> cells;
};

// Lays out the cells of a valid object's solid at `cell_m` (each face split into
// max(1, round(extent / cell_m)) cells per direction), all at the prior (log-odds 0).
SurfaceGrid make_surface_grid(const MapObject& object, double cell_m);

// True when the object's solid is not the one the grid was laid on.
bool solid_changed(const SurfaceGrid& grid, const MapObject& object);

// Carries log-odds over by position from `old_grid` into `grid` (SPEC 3 re-grid): each new
// cell takes the log-odds of the nearest old cell of the same face kind whose normal is
// within 45 deg of its own, whose distance along the new cell's normal is at most
// 2 * cell_m (a face that moved outward) and whose distance in the face's plane is at most
// cell_m. Cells without such a neighbour stay at the prior.
void carry_over(const SurfaceGrid& old_grid, SurfaceGrid& grid, double cell_m);

// Log-odds -> probability and the cached entropy of a cell.
double cell_probability(double log_odds);
void refresh_entropy(SurfaceCell& cell);

}  // namespace activemap::slam::completeness
