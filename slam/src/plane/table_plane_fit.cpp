#include "activemap/slam/plane/table_plane_fit.hpp"

#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace activemap::slam {

TablePlaneFit fit_table_plane(const std::vector<Eigen::Vector3d>& points, const TablePlaneFitOptions& o) {
  TablePlaneFit fit;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<int> index_of;  // cloud index -> input index
  cloud->reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    cloud->push_back(pcl::PointXYZ(static_cast<float>(points[i].x()), static_cast<float>(points[i].y()),
                                   static_cast<float>(points[i].z())));
    index_of.push_back(static_cast<int>(i));
  }
  if (static_cast<int>(cloud->size()) < std::max(3, o.min_inliers)) {
    fit.why = "too few finite points (" + std::to_string(cloud->size()) + ")";
    return fit;
  }
  const Eigen::Vector3d up = o.up_hint.normalized();
  // The plane model constrained to normals within max_tilt of up, by RANSAC. The model's
  // own generator is seeded with PCL's fixed default (12345), so runs repeat exactly.
  using Model = pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>;
  const typename Model::Ptr model(new Model(cloud));
  model->setAxis(Eigen::Vector3f(up.cast<float>()));
  model->setEpsAngle(o.max_tilt_deg * std::numbers::pi / 180.0);
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, o.threshold_m);
  ransac.setMaxIterations(o.max_iterations);
  struct Inliers {
    std::vector<int> indices;
  } inliers;
  if (!ransac.computeModel()) {
    fit.why = "RANSAC found no plane within " + std::to_string(o.max_tilt_deg) + " deg of up";
    return fit;
  }
  {
    pcl::Indices idx;
    ransac.getInliers(idx);
    inliers.indices.assign(idx.begin(), idx.end());
  }
  if (static_cast<int>(inliers.indices.size()) < o.min_inliers) {
    fit.why = "no plane within " + std::to_string(o.max_tilt_deg) + " deg of up with >= " +
              std::to_string(o.min_inliers) + " inliers";
    return fit;
  }
  // Least squares on the inliers: the normal is the eigenvector of the smallest eigenvalue.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int k : inliers.indices) mean += (*cloud)[static_cast<size_t>(k)].getVector3fMap().cast<double>();
  mean /= static_cast<double>(inliers.indices.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (int k : inliers.indices) {
    const Eigen::Vector3d d = (*cloud)[static_cast<size_t>(k)].getVector3fMap().cast<double>() - mean;
    C += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
  Eigen::Vector3d n = eig.eigenvectors().col(0);
  if (n.dot(up) < 0) n = -n;
  fit.plane.normal = n;
  fit.plane.d = -n.dot(mean);
  double sum2 = 0.0;
  for (int k : inliers.indices) {
    const double dist = fit.plane.height_at((*cloud)[static_cast<size_t>(k)].getVector3fMap().cast<double>());
    sum2 += dist * dist;
    fit.inliers.push_back(index_of[static_cast<size_t>(k)]);
  }
  fit.rms_m = std::sqrt(sum2 / static_cast<double>(inliers.indices.size()));
  fit.ok = true;
  return fit;
}

}  // namespace activemap::slam
