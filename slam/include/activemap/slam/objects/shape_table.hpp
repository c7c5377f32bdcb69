#pragma once
// The class-to-shape table (SPEC 2.5: data, not code), assets/shapes.yaml:
//
//   classes:
//     cup: cylinder
//     book: cuboid
//
// and the geometric fallback for a class the table does not know.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "activemap/slam/objects/object_shape.hpp"

namespace activemap::slam::objects {

class ShapeTable {
 public:
  // Parses a file; on failure returns nullopt and sets *error to "file:line: error: ...".
  static std::optional<ShapeTable> load(const std::string& path, std::string* error);
  // The same on text; `source_name` stands for the file name in errors.
  static std::optional<ShapeTable> parse(const std::string& yaml_text,
                                         const std::string& source_name, std::string* error);

  // cuboid | cylinder, or unknown when the class is not listed. Exact, case-sensitive.
  ObjectShape lookup(std::string_view class_name) const;
  size_t size() const { return table_.size(); }

 private:
  std::unordered_map<std::string, ObjectShape> table_;
};

struct ShapeFitChoice {
  ObjectShape shape = ObjectShape::unknown;  // unknown: too few points to decide
  double circle_rms = 0.0;                   // m, circle fit on the top-view outline
  double rect_rms = 0.0;                     // m, distance of the outline to the min-area rectangle
  double rect_aspect = 1.0;                  // long over short side of that best rectangle
};

// Geometric fallback: the points' top view (in the table frame of `table_normal`) is
// reduced to its outline (per 5-deg sector about the centroid, the farthest point), and
// the shape whose outline fit is better wins: circle (fit_circle) or rectangle
// (the best of 90 orientations). Needs 10 finite points.
ShapeFitChoice choose_shape_by_fit(const std::vector<Eigen::Vector3d>& points_world,
                                   const Eigen::Vector3d& table_normal = Eigen::Vector3d::UnitZ());

// The table's answer, or the fallback for an unknown class.
ObjectShape resolve_shape(const ShapeTable& table, std::string_view class_name,
                          const std::vector<Eigen::Vector3d>& points_world,
                          const Eigen::Vector3d& table_normal = Eigen::Vector3d::UnitZ());

// Beyond SPEC 2.5: the table's cylinder for a class, unless the points say clearly
// otherwise (a mustard bottle's rounded-rectangle cross-section, seen from enough sides):
// at least `min_points` points, the outline's rectangle fit at most half the circle
// fit's rms, and the rectangle at least 1.3 times as long as wide: then a cuboid. A
// cuboid class and an unknown class are as resolve_shape.
ObjectShape resolve_shape_with_evidence(const ShapeTable& table, std::string_view class_name,
                                        const std::vector<Eigen::Vector3d>& points_world,
                                        const Eigen::Vector3d& table_normal = Eigen::Vector3d::UnitZ(),
                                        int min_points = 150);

}  // namespace activemap::slam::objects
