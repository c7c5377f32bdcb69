// Every cost functor of SPEC 2.6: its AutoDiff Jacobian against central differences
// (ceres::NumericDiffCostFunction), at generic parameters away from kinks.
#include <ceres/numeric_diff_cost_function.h>
#include <gtest/gtest.h>

#include <memory>

#include "activemap/slam/objects/cost_centre_projection.hpp"
#include "activemap/slam/objects/cost_points_inside.hpp"
#include "activemap/slam/objects/cost_table_normal.hpp"
#include "activemap/slam/objects/cost_tightness.hpp"
#include "activemap/slam/objects/cost_yaw_line.hpp"
#include "synthetic.hpp"

using namespace activemap::slam;
using namespace activemap::slam::objects;
using test::kDeg;

namespace {
// x: centre (0.42, 0.06, 0.055), rpy (2, -3, 17) deg, half extents (6, 4, 5) cm.
ObjectParameters generic_x() {
  return {0.42,      0.06,           0.055,          2 * kDeg,      -3 * kDeg,
          17 * kDeg, std::log(0.06), std::log(0.04), std::log(0.05)};
}

// Residuals and the 9-column Jacobian of a cost function at x.
void evaluate(const ceres::CostFunction& f, const ObjectParameters& x, Eigen::VectorXd* r,
              Eigen::MatrixXd* J) {
  const int m = f.num_residuals();
  r->resize(m);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Jr(m,
                                                                            kObjectParameterCount);
  const double* params[] = {x.data()};
  double* jacobians[] = {Jr.data()};
  ASSERT_TRUE(f.Evaluate(params, r->data(), jacobians));
  *J = Jr;
}

template <typename Functor, int M>
void expect_jacobian_matches(Functor* functor_for_auto, Functor* functor_for_numeric,
                             const ObjectParameters& x, double tol) {
  ceres::AutoDiffCostFunction<Functor, M, kObjectParameterCount> autodiff(functor_for_auto);
  ceres::NumericDiffCostFunction<Functor, ceres::CENTRAL, M, kObjectParameterCount> numeric(
      functor_for_numeric);
  Eigen::VectorXd ra, rn;
  Eigen::MatrixXd Ja, Jn;
  evaluate(autodiff, x, &ra, &Ja);
  evaluate(numeric, x, &rn, &Jn);
  EXPECT_NEAR((ra - rn).norm(), 0.0, 1e-12);
  const double scale = std::max(1.0, Ja.cwiseAbs().maxCoeff());
  EXPECT_LT((Ja - Jn).cwiseAbs().maxCoeff() / scale, tol) << "autodiff\n"
                                                          << Ja << "\nnumeric\n"
                                                          << Jn;
  EXPECT_GT(Ja.cwiseAbs().maxCoeff(), 0.0);
}

const PinholeCamera kCam;
Isometry3 camera() { return test::look_at({0.1, -0.15, 0.4}, {0.42, 0.06, 0.05}); }
}  // namespace

TEST(CostFunctors, CentreProjectionJacobian) {
  const Eigen::Vector2d o(300, 250);
  expect_jacobian_matches<CentreProjectionCost, 2>(new CentreProjectionCost(camera(), kCam, o),
                                                   new CentreProjectionCost(camera(), kCam, o),
                                                   generic_x(), 1e-6);
  // At the true centre's projection the residual is zero.
  const auto uv = *kCam.project(camera().inverse() * Eigen::Vector3d(0.42, 0.06, 0.055));
  std::unique_ptr<ceres::CostFunction> f(CentreProjectionCost::create(camera(), kCam, uv));
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  evaluate(*f, generic_x(), &r, &J);
  EXPECT_NEAR(r.norm(), 0.0, 1e-9);
}

TEST(CostFunctors, PointInsideJacobian) {
  // Outside on all three axes (object frame ~ (0.08, -0.05, 0.07)), away from the kinks.
  const Eigen::Vector3d p(0.42 + 0.09, 0.06 - 0.03, 0.055 + 0.07);
  expect_jacobian_matches<PointInsideCost, 3>(new PointInsideCost(p), new PointInsideCost(p),
                                              generic_x(), 1e-6);
  // Inside: zero residual, zero Jacobian.
  std::unique_ptr<ceres::CostFunction> f(PointInsideCost::create({0.42, 0.06, 0.06}));
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  evaluate(*f, generic_x(), &r, &J);
  EXPECT_EQ(r.norm(), 0.0);
  EXPECT_EQ(J.norm(), 0.0);
}

// Issue 18: the written-out Jacobian of the points term equals autodiff's, outside on one,
// two or three axes, inside, and on either side of the centre; the shared rotation cache
// follows the parameters from one evaluation to the next.
TEST(CostFunctors, PointInsideAnalyticEqualsAutodiff) {
  const auto cache = std::make_shared<PointInsideAnalyticCost::RotationCache>();
  ObjectParameters x = generic_x();
  for (int pose = 0; pose < 2; ++pose) {
    if (pose == 1) x = {0.40, 0.08, 0.05, -4 * kDeg, 6 * kDeg, -70 * kDeg, std::log(0.05), std::log(0.07), std::log(0.03)};
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.51, 0.03, 0.125), Eigen::Vector3d(0.33, 0.11, 0.0),
                                     Eigen::Vector3d(0.42, 0.15, 0.055), Eigen::Vector3d(0.42, 0.06, 0.06),
                                     Eigen::Vector3d(0.30, -0.02, 0.13)}) {
      std::unique_ptr<ceres::CostFunction> autodiff(PointInsideCost::create(p));
      const PointInsideAnalyticCost analytic(p, 0.005, cache);
      Eigen::VectorXd ra, rb;
      Eigen::MatrixXd Ja, Jb;
      evaluate(*autodiff, x, &ra, &Ja);
      evaluate(analytic, x, &rb, &Jb);
      EXPECT_NEAR((ra - rb).norm(), 0.0, 1e-12) << p.transpose();
      EXPECT_NEAR((Ja - Jb).cwiseAbs().maxCoeff(), 0.0, 1e-9) << p.transpose() << "\nautodiff\n" << Ja << "\nanalytic\n" << Jb;
    }
  }
}

TEST(CostFunctors, TightnessJacobian) {
  const ImageBox det{200, 150, 420, 330};
  expect_jacobian_matches<TightnessCost, 4>(new TightnessCost(camera(), kCam, det),
                                            new TightnessCost(camera(), kCam, det), generic_x(),
                                            1e-6);
  // Sides near the border are skipped.
  std::unique_ptr<ceres::CostFunction> f(
      TightnessCost::create(camera(), kCam, ImageBox{3, 150, 635, 330}));
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  evaluate(*f, generic_x(), &r, &J);
  EXPECT_EQ(r[0], 0.0);
  EXPECT_EQ(r[2], 0.0);
  EXPECT_NE(r[1], 0.0);
  EXPECT_EQ(J.row(0).norm(), 0.0);
}

TEST(CostFunctors, YawLineJacobianAndModulo90) {
  expect_jacobian_matches<YawLineCost, 1>(new YawLineCost(12 * kDeg), new YawLineCost(12 * kDeg),
                                          generic_x(), 1e-6);
  // A line along the box's y axis (yaw + 90 deg) gives the same residual as one along x.
  for (double line : {13 * kDeg, 103 * kDeg, -77 * kDeg, 193 * kDeg}) {
    std::unique_ptr<ceres::CostFunction> f(YawLineCost::create(line));
    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    evaluate(*f, generic_x(), &r, &J);
    EXPECT_NEAR(r[0], (17.0 - 13.0) / 2.0, 1e-9) << line;
  }
}

TEST(CostFunctors, TableNormalJacobian) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.02, 0.01, 1.0).normalized();
  expect_jacobian_matches<TableNormalCost, 3>(new TableNormalCost(n), new TableNormalCost(n),
                                              generic_x(), 1e-6);
  // |r| = sin(angle) / sigma: 3 deg of pitch against +z.
  ObjectParameters x = generic_x();
  x[3] = 0.0;
  x[4] = 3 * kDeg;
  std::unique_ptr<ceres::CostFunction> f(TableNormalCost::create(Eigen::Vector3d::UnitZ()));
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  evaluate(*f, x, &r, &J);
  EXPECT_NEAR(r.norm(), std::sin(3 * kDeg) / kDeg, 1e-9);
}
