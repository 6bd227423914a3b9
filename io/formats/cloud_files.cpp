// graspscope: io/formats/cloud_files.cpp — front doors of the PLY and PCD readers, which live in
// plugins (io/plugins/) so that Open3D and PCL load only when such a file is read.
#include "io/formats/cloud_files.h"

#include <cstring>

#include "io/formats/atomic_file.h"

#include "io/formats/cloud_headers.h"
#include "io/formats/plugin_loader.h"
#include "io/plugins/cloud_plugin_abi.h"

namespace graspscope::io {

PointCloud readPly(const std::string& path) {
  validatePlyFile(path);
  auto read = reinterpret_cast<plugin::ReadCloudFn>(
      pluginSymbol("libgraspscope_ply.so", "graspscope_read_ply"));
  PointCloud cloud;
  read(path, cloud);
  return cloud;
}

PointCloud readPcd(const std::string& path) {
  validatePcdFile(path);
  auto read = reinterpret_cast<plugin::ReadCloudFn>(
      pluginSymbol("libgraspscope_pcd.so", "graspscope_read_pcd"));
  PointCloud cloud;
  read(path, cloud);
  return cloud;
}

void writePly(const std::string& path, const PointCloud& cloud) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by graspscope\n";
  out += "element vertex " + std::to_string(cloud.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (cloud.hasColors()) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "end_header\n";
  const std::size_t stride = 12 + (cloud.hasColors() ? 3 : 0);
  const std::size_t header = out.size();
  out.resize(header + stride * cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    char* p = out.data() + header + i * stride;
    std::memcpy(p, cloud.positions[i].data(), 12);
    if (cloud.hasColors()) std::memcpy(p + 12, &cloud.colors[i], 3);
  }
  writeFileAtomic(path, out);
}

}  // namespace graspscope::io
