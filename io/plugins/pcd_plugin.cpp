// graspscope: io/plugins/pcd_plugin.cpp — PCD through PCL's generic PCLPointCloud2 reader, so that
// any field layout (xyz, xyzrgb, xyzi, with normals, ...) converts without a fixed point type.
#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <cstring>

#include "engine/cloud/point_cloud.h"
#include "engine/core/error.h"
#include "io/formats/atomic_file.h"
#include "io/plugins/cloud_plugin_abi.h"

namespace graspscope::io {
namespace {

double readScalar(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return v;
    }
    case pcl::PCLPointField::UINT8:
      return *p;
    case pcl::PCLPointField::INT16: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case pcl::PCLPointField::UINT16: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case pcl::PCLPointField::INT32: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case pcl::PCLPointField::UINT32: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case pcl::PCLPointField::FLOAT32: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case pcl::PCLPointField::FLOAT64: {
      double v;
      std::memcpy(&v, p, 8);
      return v;
    }
    default:
      return 0;
  }
}

std::size_t scalarBytes(std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8:
    case pcl::PCLPointField::UINT8:
      return 1;
    case pcl::PCLPointField::INT16:
    case pcl::PCLPointField::UINT16:
      return 2;
    case pcl::PCLPointField::FLOAT64:
      return 8;
    default:
      return 4;
  }
}

}  // namespace

PointCloud readPcdWithPcl(const std::string& path) {
  requireFile(path);
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  int status = -1;
  try {
    status = reader.read(path, blob);
  } catch (const std::exception& e) {
    // PCL's header parser indexes its token vectors with at(): a header whose FIELDS, SIZE,
    // TYPE or COUNT lines disagree throws std::out_of_range (found by fuzz_pcd).
    throw Error(path, std::string("cannot read as a PCD point cloud: its header is malformed (") +
                          e.what() + ")");
  }
  if (status < 0) throw Error(path, "cannot read as a PCD point cloud (corrupt or not a PCD file)");
  const std::size_t n = static_cast<std::size_t>(blob.width) * blob.height;
  if (n == 0) throw Error(path, "PCD file has no points");
  if (blob.data.size() < n * blob.point_step) throw Error(path, "PCD data is truncated");

  const pcl::PCLPointField *fx = nullptr, *fy = nullptr, *fz = nullptr, *frgb = nullptr;
  for (const auto& f : blob.fields) {
    if (f.name == "x") fx = &f;
    if (f.name == "y") fy = &f;
    if (f.name == "z") fz = &f;
    if (f.name == "rgb" || f.name == "rgba") frgb = &f;
  }
  if (!fx || !fy || !fz) throw Error(path, "PCD file has no x, y, z fields");
  // Every value read lies inside its point (the header check refuses what PCL would misread;
  // this is the last line before memcpy).
  for (const auto& f : blob.fields) {
    const std::size_t bytes = f.name == "rgb" || f.name == "rgba" ? 4 : scalarBytes(f.datatype);
    if (std::size_t{f.offset} + bytes > blob.point_step)
      throw Error(path, "PCD field '" + f.name + "' does not fit in a point of " +
                            std::to_string(blob.point_step) + " bytes");
  }

  PointCloud cloud;
  cloud.positions.resize(n);
  if (frgb) cloud.colors.resize(n);
  std::vector<ScalarField> extra;
  std::vector<const pcl::PCLPointField*> extraFields;
  for (const auto& f : blob.fields) {
    if (&f == fx || &f == fy || &f == fz || &f == frgb || f.count != 1 || f.name == "_") continue;
    extra.push_back({f.name, std::vector<float>(n), false});
    extraFields.push_back(&f);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* pt = blob.data.data() + i * blob.point_step;
    cloud.positions[i] =
        Eigen::Vector3f(static_cast<float>(readScalar(pt + fx->offset, fx->datatype)),
                        static_cast<float>(readScalar(pt + fy->offset, fy->datatype)),
                        static_cast<float>(readScalar(pt + fz->offset, fz->datatype)));
    if (frgb) {
      std::uint32_t packed;  // PCL packs colour as bytes B, G, R, A in a float or uint32
      std::memcpy(&packed, pt + frgb->offset, 4);
      cloud.colors[i] = {static_cast<std::uint8_t>((packed >> 16) & 0xff),
                         static_cast<std::uint8_t>((packed >> 8) & 0xff),
                         static_cast<std::uint8_t>(packed & 0xff)};
    }
    for (std::size_t k = 0; k < extra.size(); ++k)
      extra[k].values[i] =
          static_cast<float>(readScalar(pt + extraFields[k]->offset, extraFields[k]->datatype));
  }
  for (auto& f : extra)
    cloud.setField(std::move(f));
  return cloud;
}

}  // namespace graspscope::io

GRASPSCOPE_PLUGIN_EXPORT void graspscope_read_pcd(const std::string& path,
                                                  graspscope::PointCloud& cloud) {
  cloud = graspscope::io::readPcdWithPcl(path);
}
