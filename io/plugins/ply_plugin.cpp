// graspscope: io/plugins/ply_plugin.cpp — PLY through Open3D's tensor reader, which keeps custom
// per-vertex properties that the legacy reader drops.
#include <open3d/t/geometry/PointCloud.h>
#include <open3d/t/io/PointCloudIO.h>
#include <open3d/utility/Logging.h>

#include <cstring>
#include <fstream>

#include "engine/cloud/point_cloud.h"
#include "engine/core/error.h"
#include "io/formats/atomic_file.h"
#include "io/plugins/cloud_plugin_abi.h"

namespace graspscope::io {
namespace {

namespace core = open3d::core;

// Column c of an (N, k) tensor as floats.
std::vector<float> column(const core::Tensor& t, int64_t c) {
  const core::Tensor col = t.Slice(1, c, c + 1).To(core::Float32).Contiguous();
  const float* p = col.GetDataPtr<float>();
  return std::vector<float>(p, p + col.GetLength());
}

}  // namespace

PointCloud readPlyWithOpen3D(const std::string& path) {
  requireFile(path);
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  open3d::t::geometry::PointCloud t;
  open3d::t::io::ReadPointCloudOption options;
  options.remove_nan_points = false;
  options.remove_infinite_points = false;
  options.print_progress = false;
  options.format = "ply";
  if (!open3d::t::io::ReadPointCloud(path, t, options))
    throw Error(path, "cannot read as a PLY point cloud (corrupt or not a PLY file)");
  if (!t.HasPointPositions() || t.GetPointPositions().GetLength() == 0)
    throw Error(path, "PLY file has no vertices");

  PointCloud cloud;
  const core::Tensor pos = t.GetPointPositions().To(core::Float32).Contiguous();
  const int64_t n = pos.GetLength();
  if (pos.GetShape().size() != 2 || pos.GetShape()[1] != 3)
    throw Error(path, "PLY vertices are not 3-D");
  cloud.positions.resize(n);
  std::memcpy(static_cast<void*>(cloud.positions.data()), pos.GetDataPtr<float>(),
              sizeof(float) * 3 * n);

  for (const auto& [key, value] : t.GetPointAttr()) {
    if (key == "positions") continue;
    if (key == "colors") {
      const bool isFloat = value.GetDtype() == core::Float32 || value.GetDtype() == core::Float64;
      const core::Tensor c =
          (isFloat ? (value.To(core::Float32) * 255.f).Round().Clip(0, 255) : value)
              .To(core::UInt8)
              .Contiguous();
      const auto* p = c.GetDataPtr<std::uint8_t>();
      cloud.colors.resize(n);
      for (int64_t i = 0; i < n; ++i)
        cloud.colors[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
      continue;
    }
    const int64_t k = value.GetShape().size() == 2 ? value.GetShape()[1] : 1;
    const core::Tensor v = value.Reshape({n, k});
    if (key == "normals" && k == 3) {
      const char* names[] = {"normal_x", "normal_y", "normal_z"};
      for (int c = 0; c < 3; ++c)
        cloud.setField({names[c], column(v, c), false});
    } else {
      for (int64_t c = 0; c < k; ++c)
        cloud.setField({k == 1 ? key : key + "_" + std::to_string(c), column(v, c), false});
    }
  }
  return cloud;
}

}  // namespace graspscope::io

GRASPSCOPE_PLUGIN_EXPORT void graspscope_read_ply(const std::string& path,
                                                  graspscope::PointCloud& cloud) {
  cloud = graspscope::io::readPlyWithOpen3D(path);
}
