// graspscope: io/dataset/object_labels.h — one object model into the GraspNet layout: the
// model files (textured.obj, nontextured.ply, textured.sdf) and its grasp labels graded on the
// written SDF, for `synth`'s library and for a user's own mesh (`graspscope label-object`).
#pragma once

#include <cstdint>
#include <string>

#include "engine/geometry/mesh.h"
#include "engine/geometry/sdf_builder.h"
#include "engine/synth/grasp_labeler.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::io {

/// How an object is sampled and labelled. Seeds make every file reproducible.
struct ObjectLabelOptions {
  float labelSpacing = 0.005f;       ///< label points on the surface
  float modelPointSpacing = 0.003f;  ///< nontextured.ply's points
  SdfBuildOptions sdf;
  GraspLabelOptions labels;  ///< gripper (defaults: the GraspNet gripper) and μ ladder
  std::uint64_t modelPointSeed = 1, labelPointSeed = 2, collisionPointSeed = 3;
};

/// Writes models/NNN/textured.obj (comment `name`), nontextured.ply (surface samples with
/// normals) and textured.sdf (built from the OBJ as stored) where missing or stale; a stale SDF
/// removes the object's labels, which were graded on it. Returns the files written.
int writeModelFiles(const GraspNetLayout& layout, int id, const Mesh& mesh, const std::string& name,
                    const ObjectLabelOptions& options);

/// grasp_label/NNN_labels.npz graded on models/NNN/textured.sdf as written, with a progress
/// bar. Work is kept in blocks of 64 points beside the target (NNN_labels.npz.parts/), so an
/// interrupted run resumes where it stopped and writes the same bytes.
void writeObjectGraspLabels(const GraspNetLayout& layout, int id, const Mesh& mesh,
                            const std::string& name, const ObjectLabelOptions& options);

/// What decides an object's labels besides its points and its SDF (gripper, width margin,
/// collision sampling, μ ladder), as NNN_labels.npz.parts/options.txt records it: blocks made
/// with other options are not reused.
std::string labelOptionsFingerprint(const GraspLabelOptions& options);

}  // namespace graspscope::io
