// graspscope: app/cli/grasp_verbs.cpp — `graspscope nms` and `graspscope collide`.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/grasp_flags.h"
#include "app/session/grasp_requests.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/grasp/model_free_collision.h"
#include "io/dataset/input.h"
#include "io/formats/atomic_file.h"
#include "io/formats/grasp_files.h"
#include "io/formats/npy.h"

namespace graspscope::app {
namespace {

struct NmsOptions {
  std::string input, output;
  double translation = 0.03, rotationDeg = 30.0;
};

void runNms(const NmsOptions& o) {
  checkNmsThresholds(o.translation, o.rotationDeg);  // before anything is read
  checkOutputPath(o.output, {o.input}, ".npy");
  const GraspGroup grasps = io::readGraspGroup(o.input);
  const GraspGroup kept = nmsGrasps(grasps, o.translation, o.rotationDeg);
  io::writeGraspGroup(o.output, kept);
  Log::info("kept " + std::to_string(kept.size()) + " of " + std::to_string(grasps.size()) +
            " grasps; wrote " + o.output + " (float64, score descending)");
}

struct CollideOptions {
  InputFlags input;
  std::string grasps, output, report, gripperPath;
  CollisionFlags collide;
};

nlohmann::json reportJson(const GraspGroup& grasps, const std::vector<GraspCollision>& r,
                          const CollideOptions& o) {
  nlohmann::json j;
  j["version"] = 1;
  j["input"] = o.input.input;
  j["grasps"] = o.grasps;
  j["parameters"] = {{"voxel", o.collide.voxel},
                     {"approach", o.collide.approach},
                     {"threshold", o.collide.threshold},
                     {"empty_threshold", o.collide.emptyThreshold}};
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < r.size(); ++i) {
    nlohmann::json parts;
    for (int p = 0; p < kGripperPartCount; ++p)
      parts[gripperPartName(static_cast<GripperPart>(p))] = r[i].partPoints[p];
    rows.push_back({{"index", i},
                    {"score", grasps[i].score},
                    {"collides", r[i].collides},
                    {"empty", r[i].empty},
                    {"iou", r[i].iou},
                    {"inner_points", r[i].innerPoints},
                    {"part_points", parts},
                    {"worst_part", r[i].collides ? gripperPartName(r[i].worstPart()) : ""}});
  }
  j["per_grasp"] = rows;
  return j;
}

void runCollide(const CollideOptions& o) {
  const io::LoadedInput in = io::loadInput(o.input.input, o.input.options());
  std::vector<std::string> inputs = in.files;
  inputs.insert(inputs.end(), {o.grasps, o.gripperPath});
  checkOutputPath(o.output, inputs, ".npy");
  if (!o.report.empty()) {
    inputs.push_back(o.output);
    checkOutputPath(o.report, inputs, ".json");
  }
  const GraspGroup grasps = io::readGraspGroup(o.grasps);
  const GripperSpec spec =
      o.gripperPath.empty() ? io::defaultGripperSpec() : io::readGripperSpec(o.gripperPath);
  if (!(o.collide.voxel > 0)) throw Error("--voxel must be > 0");
  std::vector<Eigen::Vector3d> scene;
  scene.reserve(in.cloud.size());
  for (const auto& p : in.cloud.positions)
    scene.push_back(p.cast<double>());
  const std::vector<GraspCollision> results = collideGrasps(scene, grasps, o.collide, spec);
  std::vector<std::uint8_t> mask(results.size());
  std::size_t collided = 0, empty = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    mask[i] = results[i].collides ? 1 : 0;
    collided += mask[i];
    empty += results[i].empty ? 1 : 0;
  }
  io::writeNpy(o.output, io::DType::Bool, {mask.size()}, mask.data());
  if (!o.report.empty())
    io::writeFileAtomic(o.report, reportJson(grasps, results, o).dump(1) + "\n");
  Log::info(std::to_string(collided) + " of " + std::to_string(grasps.size()) +
            " grasps collide, " + std::to_string(empty) + " are empty; wrote " + o.output +
            " (bool, True = collides)");
}

struct LabelsToGraspsOptions {
  std::string root, output, camera = "kinect";
  int scene = 0, frame = 0;
  double friction = 0.4;
};

void runLabelsToGrasps(const LabelsToGraspsOptions& o) {
  checkOutputPath(o.output, {}, ".npy");
  const GraspGroup g = labelsToGrasps(o.root, o.scene, o.frame, o.camera, o.friction);
  io::writeGraspGroup(o.output, g);
  Log::info(std::to_string(g.size()) + " ground-truth grasps with 0 < mu <= " +
            std::to_string(o.friction).substr(0, 4) + " and no scene collision; wrote " + o.output);
}

}  // namespace

void addGraspVerbs(CLI::App& root) {
  auto l = std::make_shared<LabelsToGraspsOptions>();
  CLI::App* ltg = root.add_subcommand(
      "labels-to-grasps",
      "Ground-truth grasps of a dataset frame as a GraspGroup (graspnetAPI loadGrasp)");
  ltg->add_option("DATASET_ROOT", l->root, "Dataset root in the GraspNet layout")->required();
  ltg->add_option("--scene", l->scene, "Scene id")->capture_default_str();
  ltg->add_option("--frame", l->frame, "Frame (annotation) id")->capture_default_str();
  ltg->add_option("--camera", l->camera, "kinect or realsense")->capture_default_str();
  ltg->add_option("--friction", l->friction,
                  "Keep grasps with 0 < mu <= this (graspnetAPI default 0.4)")
      ->capture_default_str();
  ltg->add_option("-o,--output", l->output, "GraspGroup .npy (float64), score = 1.1 - mu")
      ->required();
  ltg->callback([l] { runLabelsToGrasps(*l); });

  auto n = std::make_shared<NmsOptions>();
  CLI::App* nms =
      root.add_subcommand("nms",
                          "Grasp NMS with graspnetAPI's semantics (score descending, translation "
                          "AND rotation closer than the thresholds)");
  nms->add_option("IN", n->input, "GraspGroup .npy (N x 17)")->required();
  nms->add_option("-o,--output", n->output, "Kept grasps, float64, score descending")->required();
  nms->add_option("--translation", n->translation, "Translation threshold (m)")
      ->capture_default_str();
  nms->add_option("--rotation-deg", n->rotationDeg, "Rotation threshold (degrees)")
      ->capture_default_str();
  nms->callback([n] { runNms(*n); });

  auto c = std::make_shared<CollideOptions>();
  CLI::App* collide = root.add_subcommand(
      "collide",
      "Model-free collision check of grasps against a scene (graspnet-baseline's detector)");
  c->input.add(*collide);
  collide->add_option("--grasps", c->grasps, "GraspGroup .npy (N x 17)")->required();
  collide->add_option("-o,--output", c->output, "MASK.npy: bool (N,), True = collides")->required();
  collide->add_option("--report", c->report,
                      "Also write per-grasp details (parts hit, inner points) as JSON");
  collide->add_option("--gripper", c->gripperPath,
                      "Gripper dimensions JSON (default: assets/grippers/graspnet.json)");
  c->collide.add(*collide);
  collide->callback([c] { runCollide(*c); });
}

}  // namespace graspscope::app
