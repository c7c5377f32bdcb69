#include "activemap/slam/objects/circle_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "activemap/slam/objects/tight_box.hpp"

namespace activemap::slam::objects {

namespace {
double rms_of(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& c, double r) {
  double s = 0.0;
  for (const auto& p : pts) {
    const double e = (p - c).norm() - r;
    s += e * e;
  }
  return std::sqrt(s / static_cast<double>(pts.size()));
}

std::vector<Eigen::Vector2d> finite_points(const std::vector<Eigen::Vector2d>& in,
                                           bool* all_finite) {
  std::vector<Eigen::Vector2d> out;
  *all_finite = true;
  for (const auto& p : in) {
    if (p.allFinite())
      out.push_back(p);
    else
      *all_finite = false;
  }
  return out;
}

// The finite points of `input` in *pts; false (and f's status set) when a point is not
// finite or fewer than 3 are left.
bool usable_points(const std::vector<Eigen::Vector2d>& input, std::vector<Eigen::Vector2d>* pts, CircleFit* f) {
  bool all_finite = true;
  *pts = finite_points(input, &all_finite);
  if (!all_finite) {
    f->status = Status::non_finite_input;
    return false;
  }
  if (pts->size() < 3) {
    f->status = Status::too_few_points;
    return false;
  }
  return true;
}
}  // namespace

CircleFit fit_circle_kasa(const std::vector<Eigen::Vector2d>& input) {
  CircleFit f;
  std::vector<Eigen::Vector2d> pts;
  if (!usable_points(input, &pts, &f)) return f;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  // Centred coordinates for conditioning: x^2 + y^2 + D x + E y + F = 0.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double scale = 0.0;
  for (const auto& p : pts) scale = std::max(scale, (p - mean).norm());
  if (!(scale > 0.0)) {
    f.status = Status::degenerate;
    return f;
  }
  for (const auto& p : pts) {
    const Eigen::Vector2d q = (p - mean) / scale;
    const Eigen::Vector3d row(q.x(), q.y(), 1.0);
    A += row * row.transpose();
    b -= row * q.squaredNorm();
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
  if (lu.rank() < 3) {
    f.status = Status::degenerate;
    return f;
  }
  const Eigen::Vector3d x = lu.solve(b);
  const Eigen::Vector2d c(-0.5 * x[0], -0.5 * x[1]);
  const double r2 = c.squaredNorm() - x[2];
  // Collinear points give a huge circle: refuse beyond 1000 x the spread.
  if (!(r2 > 0.0) || !std::isfinite(r2) || std::sqrt(r2) > 1e3) {
    f.status = Status::degenerate;
    return f;
  }
  f.centre = mean + scale * c;
  f.radius = scale * std::sqrt(r2);
  f.rms = rms_of(pts, f.centre, f.radius);
  return f;
}

namespace {
// A step this short (m) ends the Gauss-Newton refinement: at convergence the step is rounding
// noise, and halving it 20 times, each a pass over the points, found nothing (issue 18).
constexpr double kMinStep_m = 1e-12;
// A Gauss-Newton step this short (m) ends it: converged (Gauss-Newton's steps shrink
// quadratically, 1e-9 m is a millionth of a millimetre).
constexpr double kConverged_m = 1e-9;

// Gauss-Newton with step halving on sum (|p - c| - r)^2 from f's circle (f.status ok).
CircleFit refine_circle(const std::vector<Eigen::Vector2d>& pts, CircleFit f, int max_iterations) {
  Eigen::Vector3d x(f.centre.x(), f.centre.y(), f.radius);
  // |p - c| of every point at x (and at a trial circle): the cost and the next Jacobian share
  // them.
  std::vector<double> dist(pts.size()), trial(pts.size());
  auto cost = [&](const Eigen::Vector3d& v, std::vector<double>* d) {
    double s = 0.0;
    for (size_t i = 0; i < pts.size(); ++i) {
      const double n = (pts[i] - v.head<2>()).norm();
      (*d)[i] = n;
      const double e = n - v[2];
      s += e * e;
    }
    return s;
  };
  double c0 = cost(x, &dist);
  for (int it = 0; it < max_iterations; ++it) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d d = pts[i] - x.head<2>();
      const double n = dist[i];
      if (n < 1e-12) continue;
      const Eigen::Vector3d J(-d.x() / n, -d.y() / n, -1.0);
      const double r = n - x[2];
      JtJ += J * J.transpose();
      Jtr += J * r;
    }
    const Eigen::Vector3d step = JtJ.ldlt().solve(-Jtr);
    if (!step.allFinite()) break;
    double t = 1.0;
    bool improved = false;
    const double step_norm = step.norm();
    for (int h = 0; h < 20 && t * step_norm >= kMinStep_m; ++h, t *= 0.5) {
      const Eigen::Vector3d xn = x + t * step;
      const double cn = cost(xn, &trial);
      if (cn <= c0 && xn[2] > 0.0) {
        x = xn;
        dist.swap(trial);
        improved = c0 - cn > 1e-18 * std::max(1.0, c0);
        c0 = cn;
        break;
      }
    }
    f.iterations = it + 1;
    if (!improved || step_norm < kConverged_m) break;
  }
  f.centre = x.head<2>();
  f.radius = x[2];
  f.rms = rms_of(pts, f.centre, f.radius);
  return f;
}
}  // namespace

CircleFit fit_circle(const std::vector<Eigen::Vector2d>& input, int max_iterations) {
  CircleFit f = fit_circle_kasa(input);
  if (f.status != Status::ok) return f;
  bool all_finite = true;
  return refine_circle(finite_points(input, &all_finite), f, max_iterations);
}

CircleFit fit_circle_from(const std::vector<Eigen::Vector2d>& input, const CircleFit& start, int max_iterations) {
  if (start.status != Status::ok || !start.centre.allFinite() || !(start.radius > 0.0)) return fit_circle(input, max_iterations);
  CircleFit f;
  std::vector<Eigen::Vector2d> pts;
  if (!usable_points(input, &pts, &f)) return f;
  f.centre = start.centre;
  f.radius = start.radius;
  return refine_circle(pts, f, max_iterations);
}

namespace {
constexpr double kMaxRadiusPerDiagonal = 0.75;
}  // namespace

namespace {
CircleFit boundary_rounds(const std::vector<Eigen::Vector2d>& input, const CircleFit* start, double inside_margin_m,
                          int rounds, int min_kept);
}  // namespace

CircleFit fit_circle_boundary(const std::vector<Eigen::Vector2d>& input, double inside_margin_m, int rounds,
                              int min_kept) {
  return boundary_rounds(input, nullptr, inside_margin_m, rounds, min_kept);
}

CircleFit fit_circle_boundary_from(const std::vector<Eigen::Vector2d>& input, const CircleFit& start,
                                   double inside_margin_m, int rounds, int min_kept) {
  return boundary_rounds(input, &start, inside_margin_m, rounds, min_kept);
}

namespace {
constexpr double kWarmCentre_m = 0.01, kWarmRadiusBelow_m = 0.002;

CircleFit boundary_rounds(const std::vector<Eigen::Vector2d>& input, const CircleFit* start, double inside_margin_m,
                          int rounds, int min_kept) {
  CircleFit f = fit_circle(input);
  if (f.status != Status::ok) return f;
  // A circle through the points spans at least an 80 deg arc of it (a wall seen from one
  // side, the top disc): a radius beyond 0.75 of their bounding box's diagonal (1.03 r for
  // an 80 deg arc, 1.7 r for a half circle) is no circle of theirs. From a short or nearly
  // straight arc a plain fit can come out at 30 cm for a 4.5 cm mug (and the mug's solid
  // then swallows its neighbours); a boundary round beyond it kept one side of the cloud
  // only, and from there the rounds run off.
  Eigen::Vector2d lo = input.front(), hi = input.front();
  for (const auto& p : input) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double max_radius = kMaxRadiusPerDiagonal * (hi - lo).norm() + inside_margin_m;
  if (f.radius > max_radius) {
    f.status = Status::degenerate;
    return f;
  }
  size_t kept_before = input.size();
  if (start && start->status == Status::ok && start->centre.allFinite() && std::isfinite(start->radius) &&
      (start->centre - f.centre).norm() <= kWarmCentre_m && start->radius >= f.radius - kWarmRadiusBelow_m &&
      start->radius <= max_radius) {
    f.centre = start->centre;
    f.radius = start->radius;
    f.rms = rms_of(input, f.centre, f.radius);
    kept_before = 0;  // the first round always refits
  }
  for (int round = 0; round < rounds; ++round) {
    std::vector<Eigen::Vector2d> outer;
    for (const auto& p : input)
      if ((p - f.centre).norm() >= f.radius - inside_margin_m) outer.push_back(p);
    if (outer.size() == kept_before || static_cast<int>(outer.size()) < min_kept) break;
    // From the last round's circle (issue 18): it lies near this round's, where a fresh
    // algebraic start lies inside it and needs several more Gauss-Newton steps.
    const CircleFit g = fit_circle_from(outer, f);
    if (g.status != Status::ok || g.radius > max_radius) break;
    // A circle that moved less than a micrometre keeps the next round's set (issue 18).
    const bool settled = (g.centre - f.centre).norm() < 1e-6 && std::abs(g.radius - f.radius) < 1e-6;
    f = g;
    kept_before = outer.size();
    if (settled) break;
  }
  return f;
}
}  // namespace

namespace {
constexpr double kWallBottomGap_m = 0.005;  // wall points: above the table by this, m
constexpr double kWallTopGap_m = 0.008;     // ... and below the top by this, m
constexpr int kMinWallPoints = 30;
constexpr double kMaxWallCorrection_m = 0.004;  // the wall circle may move the radius and centre this far, m

double quantile(std::vector<double> v, double q) {
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}
constexpr double kBand_m = 0.015;         // height bands of the taper test, m
constexpr int kMinBandPoints = 15;
// Issue 18: the boundary circle fits (20 rounds of Gauss-Newton over the points) take at
// most this many points, every k-th of the top view (the mapper's points come sorted by x,
// so a stride is a spatially even sample): an object seen from all around holds 8000 points,
// and 1000 fix a circle to a few tenths of a millimetre under 2-4 mm of depth noise.
constexpr size_t kMaxCirclePoints = 1000;

std::vector<Eigen::Vector2d> bounded_sample(const std::vector<Eigen::Vector2d>& pts) {
  if (pts.size() <= kMaxCirclePoints) return pts;
  const size_t k = (pts.size() + kMaxCirclePoints - 1) / kMaxCirclePoints;
  std::vector<Eigen::Vector2d> out;
  out.reserve(pts.size() / k + 1);
  for (size_t i = 0; i < pts.size(); i += k) out.push_back(pts[i]);
  return out;
}
constexpr double kMinBandArc_rad = 1.05;  // 60 deg of the circle seen in a band
constexpr double kTaperMargin_m = 0.001;  // a band this much wider than the circle: a taper
constexpr double kMaxTaperRatio = 1.4;
}  // namespace

double widest_band_radius(const std::vector<Eigen::Vector2d>& top_view, const std::vector<double>& heights,
                          const Eigen::Vector2d& centre, double z_low, double z_high) {
  if (top_view.size() != heights.size() || !(z_high > z_low)) return std::numeric_limits<double>::quiet_NaN();
  const int bands = std::max(1, static_cast<int>(std::floor((z_high - z_low) / kBand_m)));
  const double step = (z_high - z_low) / bands;
  std::vector<std::vector<double>> radii(static_cast<size_t>(bands));
  std::vector<std::vector<double>> angles(static_cast<size_t>(bands));
  for (size_t i = 0; i < heights.size(); ++i) {
    if (!(heights[i] >= z_low) || !(heights[i] < z_high)) continue;
    const int k = std::min(bands - 1, static_cast<int>((heights[i] - z_low) / step));
    const Eigen::Vector2d d = top_view[i] - centre;
    radii[static_cast<size_t>(k)].push_back(d.norm());
    angles[static_cast<size_t>(k)].push_back(std::atan2(d.y(), d.x()));
  }
  double widest = std::numeric_limits<double>::quiet_NaN();
  double below = 0.0;  // the last qualifying band's radius
  for (size_t k = 0; k < radii.size(); ++k) {
    if (static_cast<int>(radii[k].size()) < kMinBandPoints) continue;
    // The arc the band covers: 2 pi minus its largest angular gap.
    auto& a = angles[k];
    std::sort(a.begin(), a.end());
    double gap = a.front() + 2.0 * std::numbers::pi - a.back();
    for (size_t j = 1; j < a.size(); ++j) gap = std::max(gap, a[j] - a[j - 1]);
    if (2.0 * std::numbers::pi - gap < kMinBandArc_rad) continue;
    const double r = quantile(radii[k], 0.5);
    // A taper widens upwards: a band narrower than one below it by more than the margin
    // means a bulge (a neighbour's points, a handle), not a taper.
    if (r + kTaperMargin_m < below) return std::numeric_limits<double>::quiet_NaN();
    below = std::max(below, r);
    if (!(r <= widest)) widest = r;
  }
  return widest;
}

double robust_cylinder_top(const std::vector<double>& heights, const std::vector<Eigen::Vector2d>& top_view,
                           const Eigen::Vector2d& circle_centre, double radius) {
  if (heights.empty() || heights.size() != top_view.size()) return std::numeric_limits<double>::quiet_NaN();
  const double high = quantile(heights, 0.99);
  std::vector<double> inner;
  for (size_t i = 0; i < heights.size(); ++i)
    if ((top_view[i] - circle_centre).norm() < 0.7 * radius) inner.push_back(heights[i]);
  if (inner.size() >= 20) {
    const double disc = quantile(inner, 0.5);
    if (disc > high - 0.01) return disc;  // a closed top seen from above
  }
  return high;  // an open top (its interior lies deep) or a top not seen: the rim
}

CylinderFit fit_upright_cylinder(const std::vector<Eigen::Vector3d>& points_world,
                                 const Eigen::Hyperplane<double, 3>* table, CylinderTop top_rule, bool wall_circle,
                                 bool tapered_envelope, CylinderCircles* circles) {
  CylinderFit out;
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double bottom_plane = 0.0;
  if (table) {
    const double norm = table->normal().norm();
    if (!(norm > 0.0) || !table->normal().allFinite() || !std::isfinite(table->offset())) {
      out.status = Status::non_finite_input;
      return out;
    }
    n = table->normal() / norm;
    bottom_plane = -table->offset() / norm;  // the plane's height along n
  }
  const Eigen::Matrix3d R_t = table_aligned_rotation(n, 0.0);
  const CircleFit wall_start = circles ? circles->wall : CircleFit{};
  std::vector<Eigen::Vector2d> top;
  std::vector<double> heights;
  heights.reserve(points_world.size());
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (const auto& p : points_world) {
    if (!p.allFinite()) {
      out.status = Status::non_finite_input;
      return out;
    }
    const Eigen::Vector3d q = R_t.transpose() * p;
    top.push_back(q.head<2>());
    zmin = std::min(zmin, q.z());
    zmax = std::max(zmax, q.z());
    heights.push_back(q.z());
  }
  CircleFit c = circles ? fit_circle_boundary_from(bounded_sample(top), circles->top) : fit_circle_boundary(bounded_sample(top));
  if (circles) {
    circles->top = c;
    circles->wall.status = Status::skipped;
  }
  out.status = c.status;
  if (c.status != Status::ok) return out;
  if (top_rule == CylinderTop::robust && !heights.empty())
    zmax = robust_cylinder_top(heights, top, c.centre, c.radius);
  const double z0 = table ? bottom_plane : zmin;
  if (!(zmax > z0)) {
    out.status = Status::degenerate;
    return out;
  }
  if (wall_circle) {
    // The wall alone: the top disc's rim lies up to the boundary margin inside the circle
    // and pulls it in (1-2 mm of radius), and towards the wall the camera saw.
    std::vector<Eigen::Vector2d> wall;
    for (size_t i = 0; i < heights.size(); ++i)
      if (heights[i] > z0 + kWallBottomGap_m && heights[i] < zmax - kWallTopGap_m) wall.push_back(top[i]);
    if (static_cast<int>(wall.size()) >= kMinWallPoints) {
      const CircleFit w = circles && wall_start.status == Status::ok ? fit_circle_boundary_from(bounded_sample(wall), wall_start)
                                                                     : fit_circle_boundary(bounded_sample(wall));
      if (circles) circles->wall = w;
      // A correction of the rim's pull, not a new circle: a wall fit on a short or stray arc
      // can run far (and a larger circle gathers more points at the next association).
      if (w.status == Status::ok && std::abs(w.radius - c.radius) <= kMaxWallCorrection_m &&
          (w.centre - c.centre).norm() <= kMaxWallCorrection_m)
        c = w;
    }
  }
  out.radius = c.radius;
  if (tapered_envelope) {
    const double widest = widest_band_radius(top, heights, c.centre, z0 + kWallBottomGap_m, zmax);
    if (std::isfinite(widest) && widest > c.radius + kTaperMargin_m && widest < kMaxTaperRatio * c.radius)
      out.radius = widest;
  }
  out.rms = c.rms;
  out.half_height = 0.5 * (zmax - z0);
  out.centre = R_t * Eigen::Vector3d(c.centre.x(), c.centre.y(), 0.5 * (zmax + z0));
  return out;
}

}  // namespace activemap::slam::objects
