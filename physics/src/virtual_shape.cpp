#include "virtual_shape.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "bullet_eigen.hpp"
#include "mass_properties.hpp"
#include "padded_box_shape.hpp"
#include "rigid_pose.hpp"

namespace activemap::physics {
namespace {

struct Hull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;
};

// Convex hull of points; shrink > 0 moves every face inwards by up to that much (clamped
// to a quarter of the inner radius). Returns the shrink applied.
double convex_hull(const std::vector<Eigen::Vector3d>& points, double shrink, Hull* hull) {
  std::vector<double> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer computer;
  const double applied = computer.compute(coords.data(), 3 * sizeof(double),
                                          static_cast<int>(points.size()), shrink, 0.25);
  hull->vertices.clear();
  hull->faces.clear();
  // Bullet computes on a fixed-point grid; without shrinking, take the input points the
  // hull vertices came from (exact mass properties), else the shrunk vertices.
  for (int i = 0; i < computer.vertices.size(); ++i) {
    const int original = computer.original_vertex_index[i];
    const bool exact = shrink <= 0.0 && original >= 0 && original < static_cast<int>(points.size());
    hull->vertices.push_back(exact ? points[original] : to_eigen(computer.vertices[i]));
  }
  for (int f = 0; f < computer.faces.size(); ++f) {
    std::vector<int> face;
    const btConvexHullComputer::Edge* first = &computer.edges[computer.faces[f]];
    const btConvexHullComputer::Edge* e = first;
    do {
      face.push_back(e->getSourceVertex());
      e = e->getNextEdgeOfFace();
    } while (e != first && face.size() <= hull->vertices.size());
    hull->faces.push_back(std::move(face));
  }
  return applied;
}

// Smallest distance from c to the hull's face planes.
double inner_radius(const Hull& hull, const Eigen::Vector3d& c) {
  double r = std::numeric_limits<double>::infinity();
  for (const auto& face : hull.faces) {
    if (face.size() < 3) continue;
    const Eigen::Vector3d& p0 = hull.vertices[face[0]];
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < face.size(); ++i)
      n += hull.vertices[face[i]].cross(hull.vertices[face[(i + 1) % face.size()]]);
    if (n.norm() <= 0.0) continue;
    r = std::min(r, std::abs(n.normalized().dot(p0 - c)));
  }
  return r;
}

BuiltShape build_hull(const std::vector<Eigen::Vector3d>& points, double margin_m) {
  if (points.size() < 4)
    throw std::invalid_argument("virtual body: a convex hull needs at least 4 points, got " +
                                std::to_string(points.size()));
  for (const auto& p : points)
    if (!p.allFinite()) throw std::invalid_argument("virtual body: a hull point is not finite");
  Hull hull;
  convex_hull(points, 0.0, &hull);
  SolidMoments moments;
  moments.add_convex_polyhedron(hull.vertices, hull.faces);
  // Relative to the hull's size: flat or degenerate point sets have (almost) no volume.
  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  const double diag = box.diagonal().norm();
  if (hull.faces.size() < 4 || !(moments.volume() > 1e-9 * diag * diag * diag) || diag <= 0.0)
    throw std::invalid_argument("virtual body: the hull points are coplanar or coincide (no volume)");

  BuiltShape built;
  built.volume_m3 = moments.volume();
  const PrincipalFrame pf = principal_frame(moments.centre_of_mass(), moments.inertia_about_centre());
  built.T_model_com = pf.T_frame_principal;
  built.principal_moments = pf.moments;
  built.inner_radius_m = inner_radius(hull, moments.centre_of_mass());

  // The collision hull is shrunk by the margin, which Bullet adds back all round: the
  // shape keeps its size (with edges rounded by the margin).
  Hull inner;
  const double shrink = convex_hull(points, margin_m, &inner);
  const double margin = shrink > 0.0 && inner.vertices.size() >= 4 ? shrink : 0.0;
  const Hull& source = margin > 0.0 ? inner : hull;
  const Eigen::Isometry3d T_com_model = built.T_model_com.inverse();
  auto shape = std::make_unique<btConvexHullShape>();
  for (const auto& v : source.vertices) shape->addPoint(to_bt(T_com_model * v), false);
  shape->setMargin(margin);  // before the AABB, which includes it
  shape->recalcLocalAabb();
  built.parts.push_back(std::move(shape));
  return built;
}

BuiltShape build_boxes(const std::vector<std::pair<Eigen::Isometry3d, Eigen::Vector3d>>& boxes,
                       double margin_m) {
  SolidMoments moments;
  double min_half = std::numeric_limits<double>::infinity();
  for (const auto& [T_model_box, h] : boxes) {
    if (!is_rigid_pose(T_model_box) || !h.allFinite())
      throw std::invalid_argument("virtual body: a box pose is not a finite rigid transform or its size is not finite");
    if (!(h.minCoeff() > 0.0))
      throw std::invalid_argument("virtual body: a box half extent is not positive");
    moments.add_box(T_model_box, h);
    min_half = std::min(min_half, h.minCoeff());
  }
  BuiltShape built;
  built.volume_m3 = moments.volume();
  const PrincipalFrame pf = principal_frame(moments.centre_of_mass(), moments.inertia_about_centre());
  built.T_model_com = pf.T_frame_principal;
  built.principal_moments = pf.moments;
  built.inner_radius_m = min_half;
  const Eigen::Isometry3d T_com_model = built.T_model_com.inverse();
  auto compound = std::make_unique<btCompoundShape>(false, static_cast<int>(boxes.size()));
  for (const auto& [T_model_box, h] : boxes) {
    auto box = make_padded_box_shape(to_bt(h));
    box->setMargin(std::min(margin_m, 0.25 * h.minCoeff()));  // keeps the half extents
    compound->addChildShape(to_bt(T_com_model * T_model_box), box.get());
    built.parts.push_back(std::move(box));
  }
  built.parts.push_back(std::move(compound));
  return built;
}

}  // namespace

BuiltShape build_virtual_shape(const VirtualBodyShape& shape, double margin_m) {
  if (!shape.boxes.empty()) return build_boxes(shape.boxes, margin_m);
  if (shape.points_m.empty()) throw std::invalid_argument("virtual body: empty shape (no points, no boxes)");
  return build_hull(shape.points_m, margin_m);
}

}  // namespace activemap::physics
