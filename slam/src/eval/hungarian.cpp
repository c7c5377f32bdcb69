#include "activemap/slam/eval/hungarian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace activemap::slam::eval {

namespace {
// Rectangular assignment for rows <= cols (e-maxx formulation with potentials u, v).
// a is 1-based: a[i][j], i in 1..n, j in 1..m. Returns p: p[j] = row assigned to col j.
std::vector<int> solve(const std::vector<std::vector<double>>& a, int n, int m) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a[i0][j] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  return p;
}
}  // namespace

std::vector<int> hungarian_assignment(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  std::vector<int> result(rows, -1);
  if (rows == 0 || cols == 0) return result;
  // Forbidden entries get a cost larger than any sum of admissible ones, so the
  // solver first maximises the number of admissible pairs.
  double max_finite = 0.0;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      if (std::isfinite(cost(i, j))) max_finite = std::max(max_finite, std::abs(cost(i, j)));
  const double big = (max_finite + 1.0) * (std::min(rows, cols) + 1) * 2.0;
  auto admissible = [&](int i, int j) { return std::isfinite(cost(i, j)); };
  const bool transpose = rows > cols;
  const int n = transpose ? cols : rows, m = transpose ? rows : cols;
  std::vector<std::vector<double>> a(n + 1, std::vector<double>(m + 1, 0.0));
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= m; ++j) {
      const int r = transpose ? j - 1 : i - 1, c = transpose ? i - 1 : j - 1;
      a[i][j] = admissible(r, c) ? cost(r, c) : big;
    }
  const std::vector<int> p = solve(a, n, m);
  for (int j = 1; j <= m; ++j) {
    if (p[j] == 0) continue;
    const int r = transpose ? j - 1 : p[j] - 1, c = transpose ? p[j] - 1 : j - 1;
    if (admissible(r, c)) result[r] = c;
  }
  return result;
}

double assignment_cost(const Eigen::MatrixXd& cost, const std::vector<int>& row_to_col) {
  double total = 0.0;
  for (size_t i = 0; i < row_to_col.size(); ++i)
    if (row_to_col[i] >= 0) total += cost(static_cast<int>(i), row_to_col[i]);
  return total;
}

}  // namespace activemap::slam::eval
