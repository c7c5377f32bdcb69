#include <gtest/gtest.h>

#include <random>

#include "activemap/slam/objects/centroid_t_test.hpp"
#include "activemap/slam/objects/mann_whitney.hpp"
#include "activemap/slam/objects/student_t.hpp"
#include "activemap/slam/objects/welch_t_test.hpp"

using namespace activemap::slam::objects;

TEST(StudentT, KnownQuantiles) {
  // Table values (two-sided 5 % and one-sided 5 %).
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.228139, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706205, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 8), 2.306004, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.95, 5), 2.015048, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.042272, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 1e6), 1.959966, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.025, 10), -2.228139, 1e-5);
  EXPECT_DOUBLE_EQ(student_t_quantile(0.5, 7), 0.0);
  EXPECT_NEAR(student_t_cdf(2.228139, 10), 0.975, 1e-6);
  EXPECT_NEAR(student_t_cdf(-1.0, 3) + student_t_cdf(1.0, 3), 1.0, 1e-12);
  // df = 1 is Cauchy: F(t) = 1/2 + atan(t) / pi.
  EXPECT_NEAR(student_t_cdf(0.7, 1), 0.5 + std::atan(0.7) / M_PI, 1e-12);
  EXPECT_TRUE(std::isnan(student_t_quantile(1.0, 5)));
  EXPECT_TRUE(std::isnan(student_t_cdf(1.0, -1)));
  EXPECT_NEAR(normal_cdf(1.282), 0.9000, 1e-4);
}

TEST(MannWhitney, KnownZWithAndWithoutTies) {
  // No ties: U = 0, mean 12.5, var 25 * 11 / 12.
  EXPECT_NEAR(mann_whitney_z({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}), -12.5 / std::sqrt(25.0 * 11 / 12),
              1e-12);
  // Ties: ranks 1, 3, 3, 5.5 for a -> U = 2.5; var = 16/12 (9 - 30/56).
  EXPECT_NEAR(mann_whitney_z({1, 2, 2, 3}, {2, 3, 4, 5}),
              -5.5 / std::sqrt(16.0 / 12 * (9 - 30.0 / 56)), 1e-12);
  EXPECT_TRUE(std::isnan(mann_whitney_z({}, {1, 2})));
  EXPECT_TRUE(std::isnan(mann_whitney_z({1, 1}, {1, 1})));
}

TEST(MannWhitney, SameCloudPassesShiftedCloudFails) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 0.02);
  std::vector<Eigen::Vector3d> P, Q, far;
  for (int i = 0; i < 60; ++i) P.emplace_back(n(rng), n(rng), n(rng));
  for (int i = 0; i < 600; ++i) Q.emplace_back(n(rng), n(rng), n(rng));
  for (const auto& q : Q) far.push_back(q + Eigen::Vector3d(0.03, 0, 0));
  const auto same = mann_whitney_test(P, Q);
  EXPECT_EQ(same.status, Status::ok);
  EXPECT_TRUE(same.pass) << same.z[0] << " " << same.z[1] << " " << same.z[2];
  const auto shifted = mann_whitney_test(P, far);
  EXPECT_FALSE(shifted.pass);
  EXPECT_GT(std::abs(shifted.z[0]), 1.282);
  // Seeded: same seed, same z.
  EXPECT_EQ(mann_whitney_test(P, far).z[0], shifted.z[0]);
  // Too few points; NaN.
  EXPECT_EQ(mann_whitney_test(std::vector<Eigen::Vector3d>(P.begin(), P.begin() + 19), Q).status,
            Status::too_few_points);
  auto bad = P;
  bad[3].x() = std::nan("");
  EXPECT_EQ(mann_whitney_test(bad, Q).status, Status::non_finite_input);
  EXPECT_FALSE(mann_whitney_test(bad, Q).pass);
}

TEST(CentroidTTest, HistoryAcceptsNearbyRejectsFar) {
  std::vector<Eigen::Vector3d> history;
  // Per axis values 0.1 + {-4..5} mm: mean 0.1005, s = 3.0277 mm.
  for (int i = -4; i <= 5; ++i)
    history.emplace_back(0.1 + 0.001 * i, 0.2 + 0.001 * i, 0.05 + 0.001 * i);
  const auto near = centroid_t_test({0.101, 0.201, 0.051}, history);
  EXPECT_EQ(near.status, Status::ok);
  EXPECT_TRUE(near.pass);
  EXPECT_NEAR(near.critical, student_t_quantile(0.975, 9), 1e-12);
  const double s = std::sqrt(82.5 / 9.0) * 1e-3;
  EXPECT_NEAR(near.t[0], 0.0005 / (s * std::sqrt(1.1)), 1e-9);
  // 2 cm away on y: |t| ~ 6 > 2.262.
  EXPECT_FALSE(centroid_t_test({0.101, 0.22, 0.051}, history).pass);
  // n > 8 required.
  EXPECT_EQ(centroid_t_test({0.1, 0.2, 0.05}, {history.begin(), history.begin() + 8}).status,
            Status::too_few_points);
  EXPECT_EQ(centroid_t_test({std::nan(""), 0.2, 0.05}, history).status, Status::non_finite_input);
}

TEST(WelchTTest, KnownStatisticAndDecision) {
  double t, df, p;
  ASSERT_TRUE(welch_t_statistic({1, 2, 3, 4, 5}, {2, 4, 6, 8, 10}, &t, &df, &p));
  EXPECT_NEAR(t, -3.0 / std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(df, 6.25 / 1.0625, 1e-12);
  EXPECT_NEAR(p, 2.0 * (1.0 - student_t_cdf(3.0 / std::sqrt(2.5), 6.25 / 1.0625)), 1e-12);
  EXPECT_NEAR(p, 0.1075, 2e-3);  // scipy.stats.ttest_ind(equal_var=False)
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 0.003);
  std::vector<Eigen::Vector3d> a, b, c;
  for (int i = 0; i < 15; ++i) {
    a.emplace_back(0.3 + n(rng), 0.1 + n(rng), 0.05 + n(rng));
    b.emplace_back(0.3 + n(rng), 0.1 + n(rng), 0.05 + n(rng));
    c.emplace_back(0.32 + n(rng), 0.1 + n(rng), 0.05 + n(rng));
  }
  EXPECT_TRUE(welch_t_test(a, b).pass);
  EXPECT_FALSE(welch_t_test(a, c).pass);
  EXPECT_EQ(welch_t_test(a, {b[0]}).status, Status::too_few_points);
  // Zero variance on both sides.
  ASSERT_TRUE(welch_t_statistic({1, 1, 1}, {1, 1}, &t, &df, &p));
  EXPECT_EQ(p, 1.0);
}
