// graspscope: io/dataset/dataset_frames.cpp
#include "io/dataset/dataset_frames.h"

#include <filesystem>

#include "engine/core/error.h"
#include "io/formats/frame_loader.h"
#include "io/formats/mat_file.h"

namespace graspscope::io {

RgbdFrame loadDatasetFrame(const GraspNetLayout& layout, int scene, const std::string& camera,
                           int frame, bool useWorkspaceMask) {
  FrameFiles f;
  f.color = layout.rgbPath(scene, camera, frame);
  f.depth = layout.depthPath(scene, camera, frame);
  f.meta = layout.metaPath(scene, camera, frame);
  f.label = layout.labelPath(scene, camera, frame);
  if (!std::filesystem::exists(layout.cameraDir(scene, camera)))
    throw Error(layout.cameraDir(scene, camera), "no such scene/camera in the dataset");
  for (const std::string* p : {&f.depth, &f.meta})
    if (!std::filesystem::exists(*p))
      throw Error(*p, "no such file (frame " + std::to_string(frame) + ")");
  if (!std::filesystem::exists(f.color)) f.color.clear();
  if (!std::filesystem::exists(f.label)) f.label.clear();
  if (useWorkspaceMask && std::filesystem::exists(layout.workspaceMaskPath(scene, camera, frame)))
    f.mask = layout.workspaceMaskPath(scene, camera, frame);
  return loadFrame(f);
}

void writeMeta(const std::string& path, const PinholeIntrinsics& k, double factorDepth,
               const std::vector<int>& clsIndexes,
               const std::vector<Eigen::Matrix<double, 3, 4>>& poses) {
  if (poses.size() != clsIndexes.size())
    throw Error(path, "poses and cls_indexes differ in length");
  MatArray intr{{3, 3}, {k.fx, 0, 0, 0, k.fy, 0, k.cx, k.cy, 1}, MatClass::Double};  // column-major
  MatArray factor{{1, 1}, {factorDepth}, MatClass::Double};
  MatArray cls{{1, clsIndexes.size()}, {}, MatClass::Int64};
  for (int c : clsIndexes)
    cls.values.push_back(c);
  MatArray p{{3, 4, poses.size()}, std::vector<double>(12 * poses.size()), MatClass::Single};
  for (std::size_t o = 0; o < poses.size(); ++o)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        p.values[r + 3 * (c + 4 * o)] = poses[o](r, c);
  writeMat(
      path,
      {{"intrinsic_matrix", intr}, {"factor_depth", factor}, {"cls_indexes", cls}, {"poses", p}});
}

}  // namespace graspscope::io
