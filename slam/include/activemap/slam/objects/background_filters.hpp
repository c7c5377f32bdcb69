#pragma once
// Background removal of an object's back-projected points (SPEC 2.2).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace activemap::slam::objects {

// Q3 + whisker * IQR of the values (quartiles by linear interpolation, "type 7");
// NaN when there is no finite value.
double boxplot_upper_fence(const std::vector<double>& values, double whisker = 1.5);

// Box-plot depth rule: keep[i] = depth i <= Q3 + 1.5 IQR (camera depth, m). Non-finite
// depths are dropped.
std::vector<char> depth_boxplot_keep(const std::vector<double>& depths, double whisker = 1.5);

// Table-distance rule: keep[i] = signed distance of point i above the table plane
// >= min_height (m). Points within 1 cm of the plane, and those below it, are dropped.
// The plane's normal points up (away from the table); it need not be unit length.
std::vector<char> table_distance_keep(const std::vector<Eigen::Vector3d>& points_world,
                                      const Eigen::Hyperplane<double, 3>& table,
                                      double min_height = 0.01);

// The entries of `values` whose keep flag is set.
template <typename T>
std::vector<T> select_kept(const std::vector<T>& values, const std::vector<char>& keep) {
  std::vector<T> out;
  for (size_t i = 0; i < values.size() && i < keep.size(); ++i)
    if (keep[i]) out.push_back(values[i]);
  return out;
}

}  // namespace activemap::slam::objects
