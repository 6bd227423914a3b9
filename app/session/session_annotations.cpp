// graspscope: app/session/session_annotations.cpp — a session's annotation sidecar, bound to the
// input's own points: a frame's depth pixels, so every colouring of the frame (whichever subset of
// its pixels it shows) and every verb read the same labels.
#include <cctype>
#include <filesystem>

#include "app/session/request_parsing.h"
#include "app/session/scene_session.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/graspness/workspace_mask.h"
#include "io/annotation/annotation_sidecar.h"
#include "io/dataset/graspness_files.h"
#include "io/dataset/graspnet_layout.h"

namespace graspscope::app {
namespace fs = std::filesystem;

AnnotationPointSpace SceneSession::annotationSpace() const {
  const bool framePixels = input_.frame && !bundle_ && input_.pixelIndex.size() == cloud().size();
  return framePixels ? AnnotationPointSpace::FramePixels : AnnotationPointSpace::CloudPoints;
}

std::size_t SceneSession::annotationPointCount() const {
  if (annotationSpace() == AnnotationPointSpace::CloudPoints) return cloud().size();
  return static_cast<std::size_t>(input_.frame->width) *
         static_cast<std::size_t>(input_.frame->height);
}

std::size_t SceneSession::annotationIndexOf(std::size_t point) const {
  if (annotationSpace() == AnnotationPointSpace::CloudPoints) return point;
  return static_cast<std::size_t>(input_.pixelIndex[point]);
}

void SceneSession::setAnnotationField(const std::vector<PointLabel>& labels) {
  ScalarField f{kAnnotationField, std::vector<float>(input_.cloud.size(), 0.f), true};
  if (!labels.empty())
    for (std::size_t i = 0; i < f.values.size(); ++i) {
      const std::size_t k = annotationIndexOf(i);
      if (k < labels.size()) f.values[i] = static_cast<float>(labels[k]);
    }
  input_.cloud.setField(std::move(f));
}

AnnotationDocument SceneSession::newAnnotationDocument() const {
  AnnotationDocument doc;
  doc.input = options_.input.input;
  if (dataset_)
    doc.input += " scene " + std::to_string(options_.input.scene) + " " + options_.input.camera +
                 " frame " + std::to_string(options_.input.frame);
  doc.graspsFile = options_.grasps;
  doc.pointSpace = annotationSpace();
  doc.pointCount = annotationPointCount();
  return doc;
}

namespace {

/// The pixels of the clouds a version-1 sidecar of a frame may have counted: the cloud shown now,
/// and for a dataset frame the cloud of the RGB colouring (every depth pixel) and GraspNet's
/// masked cloud (what the graspness colouring showed).
std::vector<std::vector<std::int32_t>> legacyPixelLists(const io::LoadedInput& in,
                                                        const InputFlags& flags, bool dataset) {
  std::vector<std::vector<std::int32_t>> lists{in.pixelIndex};
  if (dataset && in.frame) {
    try {
      io::InputOptions plain = flags.options();
      plain.groundTruthGraspness = false;
      const io::LoadedInput rgb = io::loadInput(flags.input, plain);
      lists.push_back(rgb.pixelIndex);
      const io::GraspNetLayout layout(flags.input);
      const std::vector<std::uint8_t> mask = graspnetFrameMask(
          *rgb.frame, io::cameraToTable(layout, flags.scene, flags.camera, flags.frame), 0.02);
      std::vector<std::int32_t> masked;
      for (std::size_t p = 0; p < mask.size(); ++p)
        if (mask[p]) masked.push_back(static_cast<std::int32_t>(p));
      lists.push_back(std::move(masked));
    } catch (const Error&) {
      // No labels or poses: only the cloud shown now can be the one it counted.
    }
  }
  return lists;
}

}  // namespace

AnnotationDocument SceneSession::bindAnnotations(AnnotationDocument doc,
                                                 const std::string& sidecar) const {
  const AnnotationPointSpace space = annotationSpace();
  const std::size_t count = annotationPointCount();
  if (doc.pointSpace == space && doc.pointCount == count) return doc;
  const std::string shown = dataset_ ? newAnnotationDocument().input : options_.input.input;
  if (doc.version == 1 && space == AnnotationPointSpace::FramePixels) {
    // Version 1 counted the points of the colouring it was made in; find that cloud's pixels.
    for (const auto& pixels : legacyPixelLists(input_, options_.input, dataset_)) {
      if (pixels.size() != doc.pointCount) continue;
      std::vector<PointLabel> labels;
      if (!doc.pointLabels.empty()) {
        labels.assign(count, PointLabel::Unlabelled);
        for (std::size_t i = 0; i < pixels.size(); ++i)
          labels[static_cast<std::size_t>(pixels[i])] = doc.pointLabels[i];
      }
      doc.pointLabels = std::move(labels);
      doc.pointSpace = space;
      doc.pointCount = count;
      doc.version = io::kAnnotationVersion;
      Log::info(sidecar +
                ": a version-1 sidecar, read per pixel of the frame (saved so on the "
                "next edit)");
      return doc;
    }
    throw Error(sidecar, "is a version-1 sidecar for a cloud of " + std::to_string(doc.pointCount) +
                             " points, which is none of " + shown +
                             "'s clouds (another input's sidecar?)");
  }
  const char* unit = doc.pointSpace == AnnotationPointSpace::FramePixels ? " pixels" : " points";
  const char* have = space == AnnotationPointSpace::FramePixels ? " depth pixels" : " points shown";
  throw Error(sidecar, "annotates " + std::to_string(doc.pointCount) + unit + " but " + shown +
                           " has " + std::to_string(count) + have + " (another input's sidecar?)");
}

std::vector<std::string> SceneSession::inputFiles() const {
  std::vector<std::string> in = input_.files;
  const auto& o = options_;
  for (const std::string& f : {o.input.input, o.bundle, o.grasps, o.verdicts, o.compareGrasps,
                               o.compareVerdicts, o.model, o.input.label})
    if (!f.empty() && f.rfind("builtin:", 0) != 0 && f != "default") in.push_back(f);
  for (const std::string& field : o.input.fields) {
    const auto eq = field.find('=');
    if (eq != std::string::npos) in.push_back(field.substr(eq + 1));
  }
  in.insert(in.end(), o.otherInputs.begin(), o.otherInputs.end());
  return in;
}

namespace {

/// A sidecar is a JSON file that is no input: saving annotations over a grasp file (or reading
/// one as a "damaged sidecar") would destroy it.
void checkSidecarPath(const std::string& sidecar, const std::vector<std::string>& inputs,
                      bool given) {
  const char* what = given ? "--annotations " : "the annotation sidecar ";
  std::string ext = fs::path(sidecar).extension().string();
  for (char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".json")
    throw Error(what + sidecar, "a sidecar path must end in .json (it is written as JSON)");
  std::error_code ec;
  for (const std::string& in : inputs) {
    if (in.empty() || fs::is_directory(in, ec)) continue;
    if (sameFile(sidecar, in))
      throw Error(what + sidecar, "is also an input (" + in +
                                      "): annotations are never read from or saved over an input");
  }
}

}  // namespace

void SceneSession::loadAnnotationSidecar() {
  annotations_.reset();
  annotationWarning_.clear();
  const std::string sidecar = annotationPath();
  if (sidecar.empty()) return;
  checkSidecarPath(sidecar, inputFiles(), sidecar == options_.annotations);
  AnnotationDocument doc = newAnnotationDocument();
  if (fs::exists(sidecar)) {
    io::SidecarRead read =
        io::readSidecar(sidecar, options_.editsAnnotations ? io::DamagedSidecar::CopyAside
                                                           : io::DamagedSidecar::Leave);
    if (read.document) {
      doc = bindAnnotations(std::move(*read.document), sidecar);
    } else if (options_.editsAnnotations) {
      // A damaged file must not lock the frame, nor be lost by the next save over it.
      annotationWarning_ = sidecar + " is damaged (" + read.problem + "); its bytes are kept in " +
                           read.keptAs + " and the frame opens with no annotations";
      Log::warn(annotationWarning_);
    } else {
      annotationWarning_ = sidecar + " is damaged (" + read.problem +
                           "): drawn without annotations, and the file is left as it is";
      Log::warn(annotationWarning_);
    }
  }
  setAnnotationField(doc.pointLabels);
  annotations_ = std::move(doc);
}

}  // namespace graspscope::app
