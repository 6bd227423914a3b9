// graspscope: tests/support/scene_grasps.cpp
#include "tests/support/scene_grasps.h"

#include <Eigen/Geometry>
#include <cmath>

namespace graspscope::test {

Grasp topDownGrasp(const Eigen::Vector3d& point, double yaw, double width, double score) {
  Grasp g;
  const Eigen::Vector3d x(0, 0, -1), y(std::cos(yaw), std::sin(yaw), 0);
  g.rotation.col(0) = x;
  g.rotation.col(1) = y;
  g.rotation.col(2) = x.cross(y);
  g.translation = point;
  g.width = width;
  g.depth = 0.02;
  g.score = score;
  return g;
}

GraspGroup tableTopGrasps() {
  GraspGroup g;
  g.push_back(
      topDownGrasp({-0.18, 0.08, 0.10}, 0.35 + M_PI / 2, 0.09, 0.95));  // box, across its 8 cm side
  g.push_back(topDownGrasp({0.05, 0.12, 0.14}, 0.0, 0.08, 0.8));        // cylinder top
  g.push_back(topDownGrasp({0.16, -0.08, 0.10}, 1.0, 0.10, 0.5));       // sphere
  g.push_back(topDownGrasp({-0.05, -0.12, 0.04}, -0.6 + M_PI / 2, 0.07, 0.3));  // lying box
  g.push_back(topDownGrasp({0.25, 0.15, 0.0}, 0.3, 0.05, 0.1));  // on the table: collides
  return g;
}

}  // namespace graspscope::test
