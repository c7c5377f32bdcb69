#include "mass_properties.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace activemap::physics {

void SolidMoments::add_convex_polyhedron(const std::vector<Eigen::Vector3d>& vertices,
                                         const std::vector<std::vector<int>>& faces) {
  if (vertices.empty()) return;
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (const auto& v : vertices) o += v;
  o /= static_cast<double>(vertices.size());  // inside a convex polyhedron
  for (const auto& face : faces) {
    if (face.size() < 3) continue;
    // Tetrahedra (o, v0, vi, vi+1); the sign of each follows the face's winding, so
    // orient every face outwards first (its normal away from the interior point).
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    Eigen::Vector3d face_centre = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < face.size(); ++i) {
      const Eigen::Vector3d& p = vertices.at(face[i]);
      const Eigen::Vector3d& q = vertices.at(face[(i + 1) % face.size()]);
      normal += p.cross(q);  // Newell's normal
      face_centre += p;
    }
    face_centre /= static_cast<double>(face.size());
    const double sign = normal.dot(face_centre - o) >= 0.0 ? 1.0 : -1.0;
    const Eigen::Vector3d a = vertices.at(face[0]) - o;
    for (size_t i = 1; i + 1 < face.size(); ++i) {
      const Eigen::Vector3d b = vertices.at(face[i]) - o;
      const Eigen::Vector3d c = vertices.at(face[i + 1]) - o;
      const double det = sign * a.dot(b.cross(c));  // 6 x the tetrahedron's volume
      const Eigen::Vector3d s = a + b + c;
      // Tetrahedron (0, a, b, c) relative to o: V = det/6, integral of x = V s/4,
      // integral of x x^T = det/120 (a a^T + b b^T + c c^T + s s^T).
      const double v = det / 6.0;
      const Eigen::Matrix3d second_o =
          det / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
      const Eigen::Vector3d first_o = v * s / 4.0;
      // Shift from o to the frame origin: x = y + o.
      volume_ += v;
      first_ += first_o + v * o;
      second_ += second_o + first_o * o.transpose() + o * first_o.transpose() + v * o * o.transpose();
    }
  }
}

void SolidMoments::add_box(const Eigen::Isometry3d& T_frame_box, const Eigen::Vector3d& h) {
  const double v = 8.0 * h.x() * h.y() * h.z();
  const Eigen::Matrix3d R = T_frame_box.linear();
  const Eigen::Vector3d t = T_frame_box.translation();
  const Eigen::Matrix3d second_box = (v / 3.0) * h.cwiseProduct(h).asDiagonal().toDenseMatrix();
  volume_ += v;
  first_ += v * t;
  second_ += R * second_box * R.transpose() + v * t * t.transpose();
}

Eigen::Vector3d SolidMoments::centre_of_mass() const {
  if (volume_ <= 0.0) throw std::logic_error("SolidMoments: no volume");
  return first_ / volume_;
}

Eigen::Matrix3d SolidMoments::inertia_about_centre() const {
  const Eigen::Vector3d c = centre_of_mass();
  const Eigen::Matrix3d second_c = second_ - volume_ * c * c.transpose();
  return second_c.trace() * Eigen::Matrix3d::Identity() - second_c;
}

PrincipalFrame principal_frame(const Eigen::Vector3d& centre, const Eigen::Matrix3d& inertia) {
  const Eigen::Matrix3d sym = 0.5 * (inertia + inertia.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(sym);
  if (solver.info() != Eigen::Success) throw std::runtime_error("principal_frame: eigen solver failed");
  Eigen::Matrix3d R = solver.eigenvectors();
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  PrincipalFrame f;
  f.T_frame_principal.linear() = R;
  f.T_frame_principal.translation() = centre;
  f.moments = solver.eigenvalues();
  return f;
}

}  // namespace activemap::physics
