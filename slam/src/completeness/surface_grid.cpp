// Cell layout of one object's surface grid (SPEC 3): five cuboid faces, or the top disc
// and unrolled side of a cylinder.
#include "surface_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace activemap::slam::completeness {

namespace {

int cells_along(double extent, double cell_m) {
  return std::max(1, static_cast<int>(std::lround(extent / cell_m)));
}

struct Builder {
  const Isometry3 T;  // world <- object
  SurfaceGrid& grid;
  void add(const Eigen::Vector3d& p_o, const Eigen::Vector3d& n_o, FaceKind kind) {
    SurfaceCell c;
    c.position = T * p_o;
    c.normal = T.linear() * n_o;
    c.kind = kind;
    grid.cells.push_back(c);
  }
};

// A rectangular face at `offset` along axis `a` (sign s), spanning axes u and v.
void add_face(Builder& b, const Eigen::Vector3d& h, int a, double s, int u, int v, double cell_m, FaceKind kind) {
  const int nu = cells_along(2.0 * h[u], cell_m), nv = cells_along(2.0 * h[v], cell_m);
  const double du = 2.0 * h[u] / nu, dv = 2.0 * h[v] / nv;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[a] = s;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      Eigen::Vector3d p;
      p[a] = s * h[a];
      p[u] = -h[u] + (i + 0.5) * du;
      p[v] = -h[v] + (j + 0.5) * dv;
      b.add(p, n, kind);
    }
}

void add_cuboid(Builder& b, const Eigen::Vector3d& h, double cell_m) {
  add_face(b, h, 2, +1.0, 0, 1, cell_m, FaceKind::top);
  add_face(b, h, 0, +1.0, 1, 2, cell_m, FaceKind::side);
  add_face(b, h, 0, -1.0, 1, 2, cell_m, FaceKind::side);
  add_face(b, h, 1, +1.0, 0, 2, cell_m, FaceKind::side);
  add_face(b, h, 1, -1.0, 0, 2, cell_m, FaceKind::side);
}

void add_cylinder(Builder& b, double r, double hh, double cell_m) {
  // Top disc: the cells of a square grid over [-r, r]^2 whose centres lie in the disc.
  const int n = cells_along(2.0 * r, cell_m);
  const double d = 2.0 * r / n;
  const std::size_t before = b.grid.cells.size();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = -r + (i + 0.5) * d, y = -r + (j + 0.5) * d;
      if (x * x + y * y <= r * r) b.add({x, y, hh}, Eigen::Vector3d::UnitZ(), FaceKind::top);
    }
  if (b.grid.cells.size() == before) b.add({0.0, 0.0, hh}, Eigen::Vector3d::UnitZ(), FaceKind::top);
  // Side, unrolled: columns every ~cell_m of arc, rows every ~cell_m of height.
  const int na = std::max(3, cells_along(2.0 * std::numbers::pi * r, cell_m));
  const int nz = cells_along(2.0 * hh, cell_m);
  const double dz = 2.0 * hh / nz;
  for (int i = 0; i < na; ++i) {
    const double a = (i + 0.5) * 2.0 * std::numbers::pi / na;
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    for (int k = 0; k < nz; ++k) {
      Eigen::Vector3d p = r * radial;
      p.z() = -hh + (k + 0.5) * dz;
      b.add(p, radial, FaceKind::side);
    }
  }
}

}  // namespace

SurfaceGrid make_surface_grid(const MapObject& object, double cell_m) {
  SurfaceGrid grid;
  grid.object_id = object.id;
  grid.shape = object.shape;
  grid.centre = object.centre;
  grid.rpy = object.rpy;
  grid.half_extents = object.half_extents;
  if (!valid_object(object) || !(cell_m > 0.0)) return grid;
  // Guard against absurd solids: keep the grid at most max_cells by coarsening it.
  const Eigen::Vector3d& h = object.half_extents;
  const double area = object.shape == ObjectShape::cylinder
                          ? std::numbers::pi * h.x() * h.x() + 2.0 * std::numbers::pi * h.x() * 2.0 * h.z()
                          : 4.0 * h.x() * h.y() + 8.0 * (h.x() + h.y()) * h.z();
  constexpr double max_cells = 2.0e5;
  if (area / (cell_m * cell_m) > max_cells) cell_m = std::sqrt(area / max_cells);
  Builder b{object.T_world_object(), grid};
  if (object.shape == ObjectShape::cylinder)
    add_cylinder(b, object.radius(), object.half_height(), cell_m);
  else
    add_cuboid(b, object.half_extents, cell_m);
  return grid;
}

bool solid_changed(const SurfaceGrid& grid, const MapObject& object) {
  constexpr double eps = 1e-9;
  return grid.shape != object.shape || (grid.centre - object.centre).cwiseAbs().maxCoeff() > eps ||
         (grid.rpy - object.rpy).cwiseAbs().maxCoeff() > eps ||
         (grid.half_extents - object.half_extents).cwiseAbs().maxCoeff() > eps;
}

}  // namespace activemap::slam::completeness
