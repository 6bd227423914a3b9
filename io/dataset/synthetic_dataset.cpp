// graspscope: io/dataset/synthetic_dataset.cpp
#include "io/dataset/synthetic_dataset.h"

#include <algorithm>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/parallel.h"
#include "engine/core/progress.h"
#include "engine/geometry/mesh_sampling.h"
#include "engine/synth/frame_renderer.h"
#include "engine/synth/object_library.h"
#include "engine/synth/scene_collision.h"
#include "engine/synth/scene_layout.h"
#include "io/dataset/dataset_frames.h"
#include "io/dataset/graspnet_layout.h"
#include "io/dataset/object_labels.h"
#include "io/dataset/scene_collision_labels.h"
#include "io/formats/annotation_xml.h"
#include "io/formats/atomic_file.h"
#include "io/formats/grasp_files.h"
#include "io/formats/grasp_label_files.h"
#include "io/formats/mesh_files.h"
#include "io/formats/png_io.h"
#include "io/formats/sdf_file.h"

namespace graspscope::io {
namespace fs = std::filesystem;

namespace {

std::uint64_t mix(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0) {
  SplitMix64 r(seed ^ (a * 0x9E3779B97F4A7C15ull) ^ (b * 0xC2B2AE3D27D4EB4Full) ^
               (c * 0x165667B19E3779F9ull));
  return r.next();
}

std::vector<Eigen::Vector3f> pointsOf(const std::vector<SurfaceSample>& s) {
  std::vector<Eigen::Vector3f> p;
  for (const auto& x : s)
    p.push_back(x.point);
  return p;
}

ObjectLabelOptions objectOptions(const SynthOptions& o, int id) {
  ObjectLabelOptions x;
  x.labelSpacing = o.labelSpacing;
  x.modelPointSpacing = o.modelPointSpacing;
  x.sdf = o.sdf;
  x.labels = o.labels;
  x.modelPointSeed = mix(o.seed, 1, static_cast<std::uint64_t>(id));
  x.labelPointSeed = mix(o.seed, 2, static_cast<std::uint64_t>(id));
  x.collisionPointSeed = mix(o.seed, 3, static_cast<std::uint64_t>(id));
  return x;
}

void writeModels(const GraspNetLayout& layout, const std::vector<ObjectModel>& library,
                 const std::vector<int>& ids, const SynthOptions& o, SynthSummary& summary) {
  Progress progress("models (mesh, points, SDF)", ids.size());
  for (int id : ids) {
    const ObjectModel& m = library[static_cast<std::size_t>(id)];
    const int missing = (fs::exists(layout.modelPlyPath(m.id)) ? 0 : 1) +
                        (fs::exists(layout.modelObjPath(m.id)) ? 0 : 1);
    const int written = writeModelFiles(
        layout, m.id, m.mesh, m.name + " (graspscope synthetic model)", objectOptions(o, m.id));
    if (missing) ++summary.modelsWritten;
    if (written > missing) ++summary.sdfsWritten;
    progress.advance();
  }
}

// The object labels of one model, graded on its SDF as written.
void writeGraspLabels(const GraspNetLayout& layout, const ObjectModel& m, const SynthOptions& o) {
  writeObjectGraspLabels(layout, m.id, m.mesh, m.name, objectOptions(o, m.id));
}

void writeCollisionLabels(const GraspNetLayout& layout, int scene,
                          const std::vector<ObjectModel>& library,
                          const std::vector<PlacedObject>& objects, const SynthOptions& o) {
  std::vector<CollisionSceneObject> posed;
  for (const auto& obj : objects) {
    const ObjectModel& m = library[static_cast<std::size_t>(obj.modelId)];
    auto pts = pointsOf(sampleSurfaceEven(m.mesh, o.labels.collisionPointSpacing,
                                          mix(o.seed, 3, static_cast<std::uint64_t>(m.id))));
    for (auto& p : pts)
      p = (obj.objectToTable.topLeftCorner<3, 3>() * p.cast<double>() +
           obj.objectToTable.topRightCorner<3, 1>())
              .cast<float>();
    posed.push_back({obj.modelId, obj.objectToTable, std::move(pts)});
  }
  writeSceneCollisionLabels(layout, scene, posed, o.labels.gripper, o.labels.maxWidth);
}

void writeFrames(const GraspNetLayout& layout, int scene, const std::string& camera,
                 const SyntheticScene& synth, const std::vector<ObjectModel>& library,
                 const std::vector<Eigen::Matrix4d>& camToTable, const SynthOptions& o,
                 SynthSummary& summary, Progress& progress) {
  const PinholeIntrinsics k = graspNetIntrinsics(camera);
  const Eigen::Matrix4d cam0 = camToTable.front();
  std::vector<Eigen::Matrix4d> relative;
  for (const auto& t : camToTable)
    relative.push_back(cam0.inverse() * t);
  writeTransforms(layout.cameraPosesPath(scene, camera), relative);
  writeTransform(layout.cam0WrtTablePath(scene, camera), cam0);
  writeCamK(layout.camKPath(scene, camera), k);
  const auto& objects = synth.objects();
  for (int f = 0; f < static_cast<int>(camToTable.size()); ++f) {
    if (fs::exists(
            layout.annotationPath(scene, camera, f))) {  // written last: the frame is complete
      ++summary.framesSkipped;
      progress.advance();
      continue;
    }
    DepthNoise noise;
    noise.enabled = o.depthNoise;
    noise.seed = mix(o.seed, 4, static_cast<std::uint64_t>(scene),
                     static_cast<std::uint64_t>(f) * 2 + (camera == "kinect" ? 0 : 1));
    const RenderedFrame r = renderFrame(synth, k, camToTable[f], noise);
    ImageRgba8 rgb(r.width, r.height);
    for (std::size_t i = 0; i < r.color.size(); ++i) {
      rgb.pixels[4 * i] = r.color[i].r;
      rgb.pixels[4 * i + 1] = r.color[i].g;
      rgb.pixels[4 * i + 2] = r.color[i].b;
      rgb.pixels[4 * i + 3] = 255;
    }
    writePng(layout.rgbPath(scene, camera, f), rgb);
    writePngGray16(layout.depthPath(scene, camera, f), r.width, r.height, r.depthMm);
    writePngGray8(layout.labelPath(scene, camera, f), r.width, r.height, r.label);
    const Eigen::Matrix4d tableToCam = camToTable[f].inverse();
    std::vector<int> cls;
    std::vector<Eigen::Matrix<double, 3, 4>> poses;
    std::vector<AnnotatedObject> annotations;
    for (const auto& obj : objects) {
      const Eigen::Matrix4d objToCam = tableToCam * obj.objectToTable;
      cls.push_back(obj.modelId + 1);
      poses.push_back(objToCam.topRows<3>());
      const ObjectModel& m = library[static_cast<std::size_t>(obj.modelId)];
      AnnotatedObject a;
      a.objId = obj.modelId;
      a.name = m.name;
      a.path = "models/" + fs::path(layout.modelDir(m.id)).filename().string() + "/textured.obj";
      a.position = objToCam.topRightCorner<3, 1>();
      a.orientation = Eigen::Quaterniond(Eigen::Matrix3d(objToCam.topLeftCorner<3, 3>()));
      annotations.push_back(a);
    }
    writeMeta(layout.metaPath(scene, camera, f), k, 1000.0, cls, poses);
    writeAnnotations(layout.annotationPath(scene, camera, f), annotations);
    ++summary.framesWritten;
    progress.advance();
  }
}

/// splits.json: the last fifth of the scenes (at least one) is held out as "test", the rest is
/// "train"; a one-scene dataset is all "test". Evaluation reports AP per split, training
/// reads "train".
void writeSplits(const std::string& root, int scenes) {
  const int test = scenes == 1 ? 1 : std::max(1, (scenes + 2) / 5);
  std::string train = "[", held = "[";
  for (int s = 0; s < scenes; ++s) {
    std::string& list = s < scenes - test ? train : held;
    list += (list.size() > 1 ? ", " : "") + std::to_string(s);
  }
  writeFileAtomic((fs::path(root) / "splits.json").string(),
                  "{\"train\": " + train + "], \"test\": " + held + "]}\n");
}

}  // namespace

SynthSummary generateSyntheticDataset(const SynthOptions& options) {
  SynthOptions o = options;
  if (o.out.empty()) throw Error("synth needs --out DIR");
  if (o.scenes < 1 || o.frames < 1 || o.frames > 256)
    throw Error("synth needs at least one scene and 1-256 frames");
  if (o.minObjects < 1 || o.maxObjects < o.minObjects)
    throw Error("--objects MIN:MAX needs 1 <= MIN <= MAX");
  if (o.libraryModels < o.maxObjects) o.libraryModels = o.maxObjects;
  if (o.labels.gripper.height == 0) o.labels.gripper = defaultGripperSpec().evaluation;
  const GraspNetLayout layout(o.out);
  SynthSummary summary;

  const std::vector<ObjectModel> library = makeObjectLibrary(o.libraryModels, o.seed);
  std::vector<std::vector<PlacedObject>> layouts;
  for (int s = 0; s < o.scenes; ++s) {
    SplitMix64 rng(mix(o.seed, 5, static_cast<std::uint64_t>(s)));
    LayoutOptions lo;
    lo.minObjects = o.minObjects;
    lo.maxObjects = o.maxObjects;
    layouts.push_back(layoutScene(library, lo, rng));
  }
  // Only now, when every layout fits its table (--objects 50:60 does not), is a byte written.
  fs::create_directories(o.out);
  // Every layout is drawn (they are cheap and fix which models a scene uses); only this
  // shard's scenes are filmed and labelled.
  std::vector<int> scenes(static_cast<std::size_t>(o.scenes));
  for (int s = 0; s < o.scenes; ++s)
    scenes[static_cast<std::size_t>(s)] = s;
  if (o.shard) scenes = o.shard->pick(scenes);
  std::vector<int> used;
  for (int s : scenes)
    for (const auto& p : layouts[static_cast<std::size_t>(s)])
      if (std::find(used.begin(), used.end(), p.modelId) == used.end()) used.push_back(p.modelId);
  std::sort(used.begin(), used.end());
  std::vector<int> models = used;
  if (!o.shard) {
    models.clear();
    for (const auto& m : library)
      models.push_back(m.id);
  }
  writeModels(layout, library, models, o, summary);

  Progress frames("frames", scenes.size() * o.cameras.size() * static_cast<std::size_t>(o.frames));
  for (int s : scenes) {
    std::vector<int> ids;
    for (const auto& p : layouts[s])
      ids.push_back(p.modelId);
    writeObjectIdList(layout.objectIdListPath(s), ids);
    const SyntheticScene synth(library, layouts[s]);
    // The two cameras are mounted side by side: the RealSense films from a sweep shifted by
    // 3 cm. Both sweeps are fixed by the scene, so rs_wrt_kn.npy (which graspnetAPI's
    // checkDataCompleteness requires) is written whichever cameras are rendered.
    const auto sweep = [&](const std::string& camera) {
      return hemisphereTrajectory(o.frames, {}, camera == "kinect" ? 0.0 : 0.03);
    };
    for (const std::string& camera : o.cameras) {
      graspNetIntrinsics(camera);  // validates the name before any work
      writeFrames(layout, s, camera, synth, library, sweep(camera), o, summary, frames);
    }
    const std::vector<Eigen::Matrix4d> kinect = sweep("kinect"), realsense = sweep("realsense");
    std::vector<Eigen::Matrix4d> rsWrtKn;
    for (int f = 0; f < o.frames; ++f)
      rsWrtKn.push_back(kinect[f].inverse() * realsense[f]);
    writeTransforms(layout.rsWrtKnPath(s), rsWrtKn);
  }
  frames.finish();
  if (!o.shard) writeSplits(o.out, o.scenes);
  if (!o.labelsWanted) return summary;

  for (int id : used) {
    if (fs::exists(layout.graspLabelPath(id))) {
      ++summary.labelsSkipped;
      continue;
    }
    writeGraspLabels(layout, library[static_cast<std::size_t>(id)], o);
    ++summary.labelsWritten;
  }
  for (int s : scenes) {
    if (fs::exists(layout.collisionLabelPath(s))) continue;
    writeCollisionLabels(layout, s, library, layouts[s], o);
    ++summary.collisionLabelsWritten;
  }
  return summary;
}

}  // namespace graspscope::io
