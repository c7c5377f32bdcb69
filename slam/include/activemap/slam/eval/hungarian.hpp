#pragma once
// Minimum-cost assignment (Hungarian algorithm, Kuhn-Munkres with potentials, O(n^2 m)).
#include <Eigen/Core>
#include <vector>

namespace activemap::slam::eval {

// cost: rows x cols, any shape. Entries that are +inf (or NaN) are forbidden pairs.
// Returns, for each row, the assigned column or -1 (unassigned: more rows than columns,
// or every admissible column was forbidden). The assignment first maximises the number
// of admissible pairs, then minimises their total cost.
std::vector<int> hungarian_assignment(const Eigen::MatrixXd& cost);

// Total cost of an assignment (sum over assigned rows).
double assignment_cost(const Eigen::MatrixXd& cost, const std::vector<int>& row_to_col);

}  // namespace activemap::slam::eval
