#pragma once
// Circle fits on the top view and the upright cylinder of an object's points (SPEC 2.5).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "activemap/slam/objects/status.hpp"

namespace activemap::slam::objects {

struct CircleFit {
  Status status = Status::ok;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m
  double radius = 0.0;                               // m
  double rms = 0.0;                                  // rms of |p - c| - r, m
  int iterations = 0;
};

// Algebraic (Kasa) fit: least squares of x^2 + y^2 + D x + E y + F = 0.
CircleFit fit_circle_kasa(const std::vector<Eigen::Vector2d>& points);
// Kasa start, then geometric refinement (Gauss-Newton with step halving on
// sum (|p - c| - r)^2). Needs 3 finite, non-collinear points.
CircleFit fit_circle(const std::vector<Eigen::Vector2d>& points, int max_iterations = 50);
// The same refinement from `start`'s circle (a fit of nearly the same points); fit_circle
// when start is not a valid circle.
CircleFit fit_circle_from(const std::vector<Eigen::Vector2d>& points, const CircleFit& start, int max_iterations = 50);

// The circle of a point set's outer boundary: a camera above a closed cylinder sees its
// top disc (points inside the circle) and part of its wall (points on it), so a plain
// fit to all points gives too small a radius. Starting from fit_circle, repeatedly
// drops the points more than `inside_margin_m` inside the current circle and refits
// (at most `rounds` times; stops when the kept set no longer changes or fewer than
// `min_kept` points would stay). On points that all lie on a circle it equals fit_circle.
// A circle must span at least an 80 deg arc of the points: a radius above 0.75 of their
// bounding box's diagonal is Status::degenerate from the first fit, and ends the rounds
// after it (a round beyond it has kept one side of the cloud only).
CircleFit fit_circle_boundary(const std::vector<Eigen::Vector2d>& points, double inside_margin_m = 0.002,
                              int rounds = 20, int min_kept = 12);
// The same rounds from `start` (the boundary circle of nearly the same points, e.g. the last
// keyframe's; issue 18: 2-3 rounds instead of 10-20) when it lies near this fit's: its centre
// within 1 cm of the plain fit's, its radius at least the plain fit's less 2 mm and within
// the 80 deg bound; otherwise from the plain fit, as above.
CircleFit fit_circle_boundary_from(const std::vector<Eigen::Vector2d>& points, const CircleFit& start,
                                   double inside_margin_m = 0.002, int rounds = 20, int min_kept = 12);

struct CylinderFit {
  Status status = Status::ok;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // world, m
  double radius = 0.0;                               // m
  double half_height = 0.0;                          // m
  double rms = 0.0;                                  // circle fit rms, m
};

// Upright cylinder (axis = the table normal, or world z when `table` is null): boundary
// circle fit (fit_circle_boundary) on the points' top view; height from the points: from the table plane (when given) or
// the lowest point up to the top (CylinderTop).
enum class CylinderTop {
  highest,  // the highest point: depth noise puts it ~3 sigma above the true top
  robust,   // a closed top seen from above (>= 20 points inside 0.7 r, their median within
            // 1 cm of the 99th height percentile): their median; otherwise (an open top, a
            // top not seen) the 99th percentile of the heights
};
// wall_circle: the circle is then refitted (boundary fit) on the wall points alone, those
// 5 mm above the bottom to 8 mm below the top, when there are at least 30 and the fit
// moves the radius and the centre by at most 4 mm: the top disc's rim, up to the boundary
// margin inside the circle, otherwise pulls it 1-2 mm in.
// tapered_envelope: a cup wider at the rim than at the foot (or any upright solid of
// revolution) is bounded by its widest part: with the centre fixed, the median distance
// of the points in each 1.5 cm height band that has at least 15 points over a 60 deg arc;
// when the widest band lies more than 1 mm outside the circle (and within 1.4 x its
// radius, the bands never narrowing upwards) the radius is that band's.
// circles (issue 18): when given, the boundary fits start from its circles (the last fit of
// the same object, fit_circle_boundary_from) and it receives this fit's. The boundary fits
// take at most 1000 points, an even stride of them.
struct CylinderCircles {
  CircleFit top, wall;  // status not ok: none yet
  CylinderCircles() { top.status = wall.status = Status::skipped; }
};
CylinderFit fit_upright_cylinder(const std::vector<Eigen::Vector3d>& points_world,
                                 const Eigen::Hyperplane<double, 3>* table = nullptr,
                                 CylinderTop top = CylinderTop::highest, bool wall_circle = false,
                                 bool tapered_envelope = false, CylinderCircles* circles = nullptr);

// The widest height band of an upright solid about `centre` (top view, m): over bands of
// 1.5 cm between z_low and z_high, those with at least 15 points over a 60 deg arc, the
// largest median distance to the centre. NaN when no band qualifies, or when a band is
// more than 1 mm narrower than one below it (no taper: a bulge, a handle, stray points).
double widest_band_radius(const std::vector<Eigen::Vector2d>& top_view, const std::vector<double>& heights,
                          const Eigen::Vector2d& centre, double z_low, double z_high);

// The robust top height of points (heights along the axis, top-view positions), given the
// fitted circle: see CylinderTop::robust. NaN when there are no points.
double robust_cylinder_top(const std::vector<double>& heights, const std::vector<Eigen::Vector2d>& top_view,
                           const Eigen::Vector2d& circle_centre, double radius);

}  // namespace activemap::slam::objects
