// graspscope: io/formats/npy_cloud.cpp
#include "engine/core/error.h"
#include "io/formats/cloud_files.h"
#include "io/formats/npy.h"

namespace graspscope::io {

PointCloud readNpyCloud(const std::string& path) {
  const NpyArray a = readNpy(path);
  if (!a.isFloating())
    throw Error(path, "point array is " + a.describe() + "; expected (N, 3) float32 or float64");
  if (a.shape.size() != 2 || a.shape[1] != 3)
    throw Error(path, "point array is " + a.describe() + "; expected (N, 3) float32 or float64");
  if (a.shape[0] == 0) throw Error(path, "point array is empty");
  const std::vector<float> v = a.toFloat();
  PointCloud cloud;
  cloud.positions.resize(a.shape[0]);
  for (std::size_t i = 0; i < a.shape[0]; ++i)
    cloud.positions[i] = Eigen::Vector3f(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return cloud;
}

}  // namespace graspscope::io
