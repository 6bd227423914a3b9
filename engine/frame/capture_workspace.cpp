// graspscope: engine/frame/capture_workspace.cpp
#include "engine/frame/capture_workspace.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/error.h"

namespace graspscope {
namespace {

// The camera-frame point of pixel i as GraspNet back-projects it (reference §1.8).
Eigen::Vector3d pixelPoint(const RgbdFrame& f, std::size_t i) {
  const double z = f.depth[i] / f.factorDepth;
  const double u = static_cast<double>(i % static_cast<std::size_t>(f.width));
  const double v = static_cast<double>(i / static_cast<std::size_t>(f.width));
  const auto& k = f.intrinsics;
  return {(u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z};
}

double percentile(std::vector<double> v, double q) {
  const auto k = static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

// The table frame of a plane seen from a camera at the origin (see the header).
Eigen::Matrix4d tableFrame(const Plane& plane, const Eigen::Vector3d& inlierCentroid) {
  const Eigen::Vector3d z = plane.normal.cast<double>().normalized();
  const double d = plane.offset;
  // The optical axis (0, 0, t) meets the plane where t = -d / n_z; a grazing axis (or one
  // meeting it behind the camera) falls back to the inliers' centroid, dropped onto the plane.
  Eigen::Vector3d origin;
  if (z.z() < -0.2 && -d / z.z() > 0) {
    origin = {0, 0, -d / z.z()};
  } else {
    origin = inlierCentroid - (z.dot(inlierCentroid) + d) * z;
  }
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z.x() * z;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - z.y() * z;
  x.normalize();
  Eigen::Matrix4d tableToCamera = Eigen::Matrix4d::Identity();
  tableToCamera.block<3, 1>(0, 0) = x;
  tableToCamera.block<3, 1>(0, 1) = z.cross(x);
  tableToCamera.block<3, 1>(0, 2) = z;
  tableToCamera.block<3, 1>(0, 3) = origin;
  return tableToCamera.inverse();
}

}  // namespace

CaptureWorkspace findCaptureWorkspace(const RgbdFrame& frame,
                                      const CaptureWorkspaceOptions& options) {
  validateFrame(frame);
  std::vector<Eigen::Vector3f> points;
  points.reserve(frame.pixelCount());
  for (std::size_t i = 0; i < frame.pixelCount(); ++i)
    if (frame.depth[i] > 0) points.push_back(pixelPoint(frame, i).cast<float>());
  CaptureWorkspace ws;
  ws.pointsWithDepth = points.size();
  if (points.size() < 100)
    throw Error(frame.source, "has " + std::to_string(points.size()) +
                                  " pixels with depth: too few to find the support plane");
  PlaneFitOptions fit;
  fit.inlierDistance = options.planeDistance;
  const auto plane = fitDominantPlane(points, fit);
  if (!plane)
    throw Error(frame.source,
                "no support plane found: no plane holds a fifth of the points with depth "
                "(is the table in view, and the depth scale right?)");
  ws.plane = *plane;
  if (ws.plane.offset < 0) {  // the camera (the origin) must be on the normal's side
    ws.plane.normal = -ws.plane.normal;
    ws.plane.offset = -ws.plane.offset;
  }
  ws.cameraHeight = ws.plane.offset;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> inliers;
  for (const auto& p : points)
    if (std::abs(ws.plane.signedDistance(p)) <= options.planeDistance) {
      inliers.push_back(p.cast<double>());
      centroid += p.cast<double>();
    }
  ws.planeInliers = inliers.size();
  centroid /= static_cast<double>(inliers.size());
  ws.cameraToTable = tableFrame(ws.plane, centroid);
  std::vector<double> xs, ys;
  for (const auto& p : inliers) {
    const Eigen::Vector3d t =
        ws.cameraToTable.topLeftCorner<3, 3>() * p + ws.cameraToTable.topRightCorner<3, 1>();
    xs.push_back(t.x());
    ys.push_back(t.y());
  }
  const double q = options.boundsPercentile;
  const double m = options.boundsMargin;
  ws.boundsMin = {percentile(xs, q) - m, percentile(ys, q) - m};
  ws.boundsMax = {percentile(xs, 1 - q) + m, percentile(ys, 1 - q) + m};
  ws.mask = captureWorkspaceMask(frame, ws.cameraToTable, ws, options);
  for (std::uint8_t m : ws.mask)
    ws.maskPixels += m ? 1 : 0;
  return ws;
}

std::vector<std::uint8_t> captureWorkspaceMask(const RgbdFrame& frame,
                                               const Eigen::Matrix4d& cameraToTable,
                                               const CaptureWorkspace& ws,
                                               const CaptureWorkspaceOptions& options) {
  validateFrame(frame);
  std::vector<std::uint8_t> mask(frame.pixelCount(), 0);
  const Eigen::Matrix3d r = cameraToTable.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = cameraToTable.topRightCorner<3, 1>();
  for (std::size_t i = 0; i < frame.pixelCount(); ++i) {
    if (frame.depth[i] == 0) continue;
    const Eigen::Vector3d p = r * pixelPoint(frame, i) + t;
    const bool inside = p.z() >= -options.below && p.z() <= options.above &&
                        p.x() >= ws.boundsMin.x() && p.x() <= ws.boundsMax.x() &&
                        p.y() >= ws.boundsMin.y() && p.y() <= ws.boundsMax.y();
    mask[i] = inside ? 255 : 0;
  }
  return mask;
}

}  // namespace graspscope
