// PCL's SACSegmentation on the caps of sphere_fit_bench.cpp: sphere model, RANSAC, optimised
// coefficients, 5 mm threshold, radius 1–5 cm, PCL's other settings at their defaults. The same
// binary times agrimot's fit on the same points, so the two share the machine's state.

#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "caps.hpp"

namespace {

using agrimot::bench::Cap;

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const Cap& cap) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const Eigen::Vector3d& p : cap.points) {
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())));
  }
  return cloud;
}

/// Centre and radius of PCL's sphere, all zero when it found none.
Eigen::Vector4d pcl_sphere(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud) {
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_SPHERE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(0.005);
  seg.setRadiusLimits(0.01, 0.05);
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  if (coefficients.values.size() != 4) return Eigen::Vector4d::Zero();
  return {coefficients.values[0], coefficients.values[1], coefficients.values[2],
          coefficients.values[3]};
}

// Args: points per cap, leaf points in percent (the caps of BM_SphereFit).
void BM_PclSphere(benchmark::State& state) {
  const std::vector<Cap>& set = agrimot::bench::benchmark_caps(state.range(0));
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> clouds;
  double error = 0;
  for (const Cap& cap : set) {
    clouds.push_back(to_pcl(cap));
    const Eigen::Vector4d s = pcl_sphere(clouds.back());
    error += s(3) > 0 ? (s.head<3>() - cap.center).norm() : 1.0;
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pcl_sphere(clouds[k]));
    k = (k + 1) % clouds.size();
  }
  state.counters["centre_error_mm"] = 1000 * error / static_cast<double>(set.size());
}

}  // namespace

BENCHMARK(BM_PclSphere)
    ->ArgNames({"points", "leaves"})
    ->Args({2000, 15})
    ->Args({500, 0})
    ->Unit(benchmark::kMicrosecond);
