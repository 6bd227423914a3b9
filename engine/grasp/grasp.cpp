// graspscope: engine/grasp/grasp.cpp
#include "engine/grasp/grasp.h"

#include "engine/core/reference_sort.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "engine/core/error.h"

namespace graspscope {

std::array<double, kGraspRowLength> Grasp::toRow() const {
  std::array<double, kGraspRowLength> r{};
  r[0] = score;
  r[1] = width;
  r[2] = height;
  r[3] = depth;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[4 + 3 * i + j] = rotation(i, j);
  for (int i = 0; i < 3; ++i)
    r[13 + i] = translation[i];
  r[16] = objectId;
  return r;
}

Grasp Grasp::fromRow(const double* r) {
  Grasp g;
  g.score = r[0];
  g.width = r[1];
  g.height = r[2];
  g.depth = r[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      g.rotation(i, j) = r[4 + 3 * i + j];
  g.translation = Eigen::Vector3d(r[13], r[14], r[15]);
  g.objectId = r[16];
  return g;
}

void validateGraspRows(const std::vector<double>& rows, std::size_t count,
                       const std::string& source) {
  static const char* kColumns[] = {"score", "width", "height", "depth", "R00",      "R01",
                                   "R02",   "R10",   "R11",    "R12",   "R20",      "R21",
                                   "R22",   "tx",    "ty",     "tz",    "object_id"};
  for (std::size_t i = 0; i < count; ++i) {
    const double* r = &rows[i * kGraspRowLength];
    for (int c = 0; c < kGraspRowLength; ++c) {
      if (!std::isfinite(r[c])) {
        throw Error(source, "grasp row " + std::to_string(i) + " has a non-finite " + kColumns[c] +
                                " (NaN or inf); graspscope refuses dumps with NaN");
      }
    }
    const Eigen::Matrix3d R = Grasp::fromRow(r).rotation;
    const double ortho = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    const double det = R.determinant();
    if (ortho > kRotationTolerance || std::fabs(det - 1.0) > kRotationTolerance) {
      std::ostringstream os;
      os << "grasp row " << i
         << " has a rotation that is not a rotation matrix (max |R^T R - I| = " << ortho
         << ", det = " << det << "; tolerance " << kRotationTolerance << ")";
      throw Error(source, os.str());
    }
  }
}

GraspGroup graspsFromRows(const std::vector<double>& rows, std::size_t count,
                          const std::string& source) {
  if (rows.size() < count * kGraspRowLength)
    throw Error(source, "holds " + std::to_string(rows.size()) + " values for " +
                            std::to_string(count) + " grasp rows of 17");
  validateGraspRows(rows, count, source);
  GraspGroup g;
  g.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    g.push_back(Grasp::fromRow(&rows[i * kGraspRowLength]));
  return g;
}

std::vector<double> graspRows(const GraspGroup& grasps) {
  std::vector<double> rows;
  rows.reserve(grasps.size() * kGraspRowLength);
  for (const Grasp& g : grasps) {
    const auto r = g.toRow();
    rows.insert(rows.end(), r.begin(), r.end());
  }
  return rows;
}

std::vector<std::size_t> orderByScore(const GraspGroup& grasps) {
  std::vector<double> scores(grasps.size());
  for (std::size_t i = 0; i < grasps.size(); ++i)
    scores[i] = grasps[i].score;
  return libstdcxxSortDescending(scores);
}

Grasp transformed(const Grasp& g, const Eigen::Matrix4d& t) {
  Grasp out = g;
  out.rotation = t.topLeftCorner<3, 3>() * g.rotation;
  out.translation = t.topLeftCorner<3, 3>() * g.translation + t.topRightCorner<3, 1>();
  return out;
}

}  // namespace graspscope
