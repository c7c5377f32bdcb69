#include "activemap/slam/eval/convex_polyhedron.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace activemap::slam::eval {

ConvexPolyhedron box_polyhedron(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R,
                                const Eigen::Vector3d& h) {
  auto corner = [&](int sx, int sy, int sz) {
    return Eigen::Vector3d(centre + R * Eigen::Vector3d(sx * h.x(), sy * h.y(), sz * h.z()));
  };
  ConvexPolyhedron p;
  // Two faces per axis, vertices in cyclic order.
  p.faces.push_back({corner(-1, -1, -1), corner(-1, 1, -1), corner(-1, 1, 1), corner(-1, -1, 1)});
  p.faces.push_back({corner(1, -1, -1), corner(1, 1, -1), corner(1, 1, 1), corner(1, -1, 1)});
  p.faces.push_back({corner(-1, -1, -1), corner(1, -1, -1), corner(1, -1, 1), corner(-1, -1, 1)});
  p.faces.push_back({corner(-1, 1, -1), corner(1, 1, -1), corner(1, 1, 1), corner(-1, 1, 1)});
  p.faces.push_back({corner(-1, -1, -1), corner(1, -1, -1), corner(1, 1, -1), corner(-1, 1, -1)});
  p.faces.push_back({corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1), corner(-1, 1, 1)});
  return p;
}

std::vector<HalfSpace> box_half_spaces(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R,
                                       const Eigen::Vector3d& h) {
  std::vector<HalfSpace> hs;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d axis = R.col(a);
    const double c = axis.dot(centre);
    hs.push_back({axis, c + h[a]});
    hs.push_back({-axis, -c + h[a]});
  }
  return hs;
}

ConvexPolyhedron prism_polyhedron(const Polygon2& base, double z0, double z1) {
  ConvexPolyhedron p;
  const size_t n = base.size();
  if (n < 3) return p;
  std::vector<Eigen::Vector3d> bottom, top;
  for (const auto& v : base) {
    bottom.emplace_back(v.x(), v.y(), z0);
    top.emplace_back(v.x(), v.y(), z1);
  }
  p.faces.push_back(bottom);
  p.faces.push_back(top);
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    p.faces.push_back({bottom[i], bottom[j], top[j], top[i]});
  }
  return p;
}

std::vector<HalfSpace> prism_half_spaces(const Polygon2& base, double z0, double z1) {
  std::vector<HalfSpace> hs;
  const size_t n = base.size();
  if (n < 3) return hs;
  // Winding sign, so that either orientation gives outward normals.
  double area2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const auto& a = base[i];
    const auto& b = base[(i + 1) % n];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  const double sign = area2 >= 0.0 ? 1.0 : -1.0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = base[(i + 1) % n] - base[i];
    if (e.norm() < 1e-15) continue;
    const Eigen::Vector2d out = sign * Eigen::Vector2d(e.y(), -e.x()).normalized();
    const Eigen::Vector3d nrm(out.x(), out.y(), 0.0);
    hs.push_back({nrm, out.dot(base[i])});
  }
  hs.push_back({Eigen::Vector3d::UnitZ(), z1});
  hs.push_back({-Eigen::Vector3d::UnitZ(), -z0});
  return hs;
}

namespace {
// Orders points on a plane (normal n) by angle about their centroid; drops duplicates.
std::vector<Eigen::Vector3d> order_cap(std::vector<Eigen::Vector3d> pts, const Eigen::Vector3d& n,
                                       double eps) {
  if (pts.size() < 3) return {};
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  const Eigen::Vector3d u = n.unitOrthogonal();
  const Eigen::Vector3d v = n.cross(u);
  std::vector<std::pair<double, Eigen::Vector3d>> ang;
  ang.reserve(pts.size());
  for (const auto& p : pts) ang.emplace_back(std::atan2((p - c).dot(v), (p - c).dot(u)), p);
  std::sort(ang.begin(), ang.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::Vector3d> out;
  for (const auto& [a, p] : ang) {
    (void)a;
    if (out.empty() || (p - out.back()).norm() > eps) out.push_back(p);
  }
  while (out.size() > 1 && (out.front() - out.back()).norm() <= eps) out.pop_back();
  if (out.size() < 3) return {};
  return out;
}
}  // namespace

ConvexPolyhedron clip(const ConvexPolyhedron& poly, const HalfSpace& h) {
  // Tolerance relative to the size of the polyhedron.
  double scale = 0.0;
  for (const auto& f : poly.faces)
    for (const auto& v : f) scale = std::max(scale, v.cwiseAbs().maxCoeff());
  const double eps = 1e-12 * std::max(1.0, scale);
  // Nothing outside: unchanged (also keeps a face lying on the plane from being doubled
  // by a cap). Nothing inside: empty.
  bool any_out = false, any_in = false;
  for (const auto& f : poly.faces)
    for (const auto& v : f) {
      const double d = h.normal.dot(v) - h.offset;
      if (!std::isfinite(d)) return {};
      (d > eps ? any_out : any_in) = true;
    }
  if (!any_out) return poly;
  if (!any_in) return {};
  ConvexPolyhedron out;
  std::vector<Eigen::Vector3d> cap;
  for (const auto& face : poly.faces) {
    std::vector<Eigen::Vector3d> kept;
    const size_t n = face.size();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d& a = face[i];
      const Eigen::Vector3d& b = face[(i + 1) % n];
      const double da = h.normal.dot(a) - h.offset, db = h.normal.dot(b) - h.offset;
      const bool ina = da <= eps, inb = db <= eps;
      if (ina) kept.push_back(a);
      if (ina && std::abs(da) <= eps) cap.push_back(a);
      if (ina != inb) {
        const double t = da / (da - db);
        const Eigen::Vector3d p = a + t * (b - a);
        kept.push_back(p);
        cap.push_back(p);
      }
    }
    if (kept.size() >= 3) out.faces.push_back(std::move(kept));
  }
  if (out.faces.empty()) return out;
  std::vector<Eigen::Vector3d> cap_face = order_cap(std::move(cap), h.normal, eps * 10.0);
  if (!cap_face.empty()) out.faces.push_back(std::move(cap_face));
  return out;
}

ConvexPolyhedron clip(ConvexPolyhedron poly, const std::vector<HalfSpace>& hs) {
  for (const auto& h : hs) {
    // Skip (without copying) the half-spaces that contain every vertex.
    bool any_out = false;
    for (const auto& f : poly.faces) {
      for (const auto& v : f)
        if (!(h.normal.dot(v) - h.offset <= 0.0)) {
          any_out = true;
          break;
        }
      if (any_out) break;
    }
    if (!any_out) continue;
    poly = clip(poly, h);
    if (poly.empty()) break;
  }
  return poly;
}

double volume(const ConvexPolyhedron& poly) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  size_t count = 0;
  for (const auto& f : poly.faces)
    for (const auto& v : f) {
      c += v;
      ++count;
    }
  if (count == 0) return 0.0;
  c /= static_cast<double>(count);
  double vol = 0.0;
  for (const auto& f : poly.faces) {
    for (size_t i = 1; i + 1 < f.size(); ++i)
      vol += std::abs((f[0] - c).dot((f[i] - c).cross(f[i + 1] - c))) / 6.0;
  }
  return vol;
}

}  // namespace activemap::slam::eval
