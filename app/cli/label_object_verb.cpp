// graspscope: app/cli/label_object_verb.cpp — `graspscope label-object MESH --dataset ROOT --id
// NNN`: a user's mesh as a GraspNet model with grasp labels graded like the evaluator grades.
#include <cstdio>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/label_object_request.h"

namespace graspscope::app {

void addLabelObjectVerb(CLI::App& root) {
  auto q = std::make_shared<LabelObjectRequest>();
  CLI::App* verb = root.add_subcommand(
      "label-object",
      "Turn your own mesh into a GraspNet-1Billion model: models/NNN/ (textured.obj, "
      "nontextured.ply, textured.sdf) and grasp_label/NNN_labels.npz, every grasp graded by "
      "dex-net's force closure on the written SDF as graspnetAPI's evaluator grades it; "
      "resumes an interrupted run");
  verb->add_option("MESH", q->mesh, "The object's mesh: .obj, .ply or .stl (metres; see --scale)")
      ->required();
  verb->add_option("--dataset", q->dataset, "Dataset root to write into (created if missing)")
      ->required();
  verb->add_option("--id", q->id, "Model id NNN (0-999): models/NNN, grasp_label/NNN_labels.npz")
      ->required();
  verb->add_option("--scale", q->scale,
                   "Multiply the mesh's coordinates by this (0.001 for millimetres)")
      ->capture_default_str();
  verb->add_option("--spacing", q->spacing, "Spacing of the label points on the surface (m)")
      ->capture_default_str();
  verb->add_option("--sdf-dim", q->sdfDim, "Samples along the longest axis of textured.sdf")
      ->capture_default_str();
  verb->add_option("--name", q->name, "The object's name in textured.obj's header");
  verb->callback([q] {
    const LabelObjectResult r = labelObject(*q);
    std::printf(
        "%s: model %03d, %zu triangles (%zu degenerate and %zu repeated removed, %zu "
        "part(s), %s), %.3f x %.3f x %.3f m; %zu label points x 14400 grasps %s in %.1f s\n",
        q->mesh.c_str(), q->id, r.triangles, r.repair.degenerate, r.repair.duplicates,
        r.repair.components, r.repair.watertight ? "closed" : "open", r.extent.x(), r.extent.y(),
        r.extent.z(), r.labelPoints, r.labelled ? "labelled" : "already labelled", r.seconds);
  });
}

}  // namespace graspscope::app
