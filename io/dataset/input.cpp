// graspscope: io/dataset/input.cpp
#include "io/dataset/input.h"

#include <algorithm>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/scene/procedural_scene.h"
#include "io/dataset/dataset_frames.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/cloud_files.h"
#include "io/formats/frame_loader.h"

#include "io/formats/npy.h"

namespace graspscope::io {
namespace fs = std::filesystem;

namespace {
std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext;
}
}  // namespace

void attachFieldFromNpy(PointCloud& cloud, const std::string& name, const std::string& path) {
  const NpyArray a = readNpy(path);
  const bool column = a.shape.size() == 1 || (a.shape.size() == 2 && a.shape[1] == 1);
  if (!column) throw Error(path, "field array is " + a.describe() + "; expected (N,) or (N, 1)");
  if (a.shape[0] != cloud.size()) {
    throw Error(path, "field array has " + std::to_string(a.shape[0]) +
                          " values but the cloud has " + std::to_string(cloud.size()) + " points");
  }
  cloud.setField({name, a.toFloat(), false});
}

LoadedInput loadInput(const std::string& path, const InputOptions& options) {
  LoadedInput in;
  in.source = path;
  if (path == kBuiltinTableTop) {
    in.cloud = makeTableTopScene();
  } else if (GraspNetLayout::looksLikeDataset(path)) {
    const GraspNetLayout layout(path);
    RgbdFrame frame;
    std::vector<double> graspness;
    if (options.groundTruthGraspness) {
      bool fromFile = false;
      FrameGraspness g = loadFrameGraspness(layout, options.scene, options.camera, options.frame,
                                            options.graspness, &fromFile);
      const std::string file = layout.graspnessPath(options.scene, options.camera, options.frame);
      Log::info(fromFile ? "ground-truth graspness read from " + file
                         : "ground-truth graspness computed (not saved; `graspscope graspness` "
                           "writes " +
                               file + ")");
      frame = std::move(g.frame);
      graspness = std::move(g.values);
    } else {
      frame = loadDatasetFrame(layout, options.scene, options.camera, options.frame,
                               options.useWorkspaceMask);
    }

    if (!options.labelPath.empty())
      throw Error(options.labelPath,
                  "--label applies to frame folders; a dataset frame has its own label/");
    BackProjection bp = backProject(frame);
    in.cloud = std::move(bp.cloud);
    in.pixelIndex = std::move(bp.pixelIndex);
    in.frame = std::move(frame);
    in.source =
        layout.cameraDir(options.scene, options.camera) + " frame " + std::to_string(options.frame);
    const int s = options.scene, f = options.frame;
    const std::string& c = options.camera;
    in.files = {layout.rgbPath(s, c, f),          layout.depthPath(s, c, f),
                layout.labelPath(s, c, f),        layout.metaPath(s, c, f),
                layout.annotationPath(s, c, f),   layout.graspnessPath(s, c, f),
                layout.workspaceMaskPath(s, c, f)};
    if (!graspness.empty())
      in.cloud.setField(
          {"graspness", std::vector<float>(graspness.begin(), graspness.end()), false});

  } else if (fs::is_directory(path)) {
    FrameFiles files = frameFolderFiles(path, options.useWorkspaceMask);
    files.label = options.labelPath;
    RgbdFrame frame = loadFrame(files);
    for (const std::string& f : {files.color, files.depth, files.meta, files.mask, files.label})
      if (!f.empty()) in.files.push_back(f);
    BackProjection bp = backProject(frame);
    in.cloud = std::move(bp.cloud);
    in.pixelIndex = std::move(bp.pixelIndex);
    in.frame = std::move(frame);
  } else {
    if (!fs::exists(path)) throw Error(path, "no such file or folder");
    in.files.push_back(path);
    const std::string ext = lowerExtension(path);
    if (ext == ".ply") {
      in.cloud = readPly(path);
    } else if (ext == ".pcd") {
      in.cloud = readPcd(path);
    } else if (ext == ".npy") {
      in.cloud = readNpyCloud(path);
    } else {
      throw Error(path, "unknown input type '" + ext +
                            "': expected a frame folder, a .ply, .pcd or .npy cloud, or " +
                            kBuiltinTableTop);
    }
    if (!options.labelPath.empty())
      throw Error(options.labelPath, "--label applies to frame folders only");
    std::vector<std::string> files = std::move(in.files);
    in = cloudInput(std::move(in.cloud), path, options);
    in.files = std::move(files);
    return in;
  }
  for (const auto& [name, file] : options.fields)
    attachFieldFromNpy(in.cloud, name, file);
  return in;
}

LoadedInput cloudInput(PointCloud cloud, const std::string& source, const InputOptions& options) {
  LoadedInput in;
  in.source = source;
  in.cloud = std::move(cloud);
  if (options.dropNonFinite) {
    dropNonFinite(in.cloud);
  } else {
    requireFinite(in.cloud, source);
  }
  if (in.cloud.empty()) throw Error(source, "has no finite points");
  if (!in.cloud.field("height")) addHeightField(in.cloud);
  for (const auto& [name, file] : options.fields)
    attachFieldFromNpy(in.cloud, name, file);
  return in;
}

}  // namespace graspscope::io
