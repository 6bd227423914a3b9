// graspscope: app/session/annotation_picture.h — what the annotation tool shows, drawn by the
// one renderer: the capture from its own camera, every posed model over it as a veil of surface
// points in its own colour, the captured points a mesh explains tinted with it, and those the
// camera saw through a mesh (a pose that is off) in red.
#pragma once

#include <string>

#include "app/session/scene_annotation.h"
#include "engine/image/image.h"

namespace graspscope {
class PictureRenderer;
}

namespace graspscope::app {

/// The current frame of `annotation` at `width` (the height follows the capture's aspect),
/// with a legend of the objects (and their flags) when `legends`.
ImageRgba8 renderSceneAnnotation(PictureRenderer& renderer, const SceneAnnotation& annotation,
                                 int width, bool legends = true);

/// Refuses (graspscope::Error) a picture path inside `dataset` or not ending in .png.
void checkAnnotationPicturePath(const std::string& dataset, const std::string& png);

/// renderSceneAnnotation with a renderer of its own (EGL, headless) into `png`; refuses a path
/// inside the dataset (it would replace the dataset's own files) or not ending in .png.
void writeSceneAnnotationPicture(const SceneAnnotation& annotation, const std::string& png,
                                 int width);

}  // namespace graspscope::app
