// graspscope: app/session/annotation_picture.h — what the annotation tool shows, drawn by the
// one renderer: the capture from its own camera, every posed model over it as a veil of surface
// points in its own colour, the captured points a mesh explains tinted with it, and those the
// camera saw through a mesh (a pose that is off) in red.
#pragma once

#include <string>

#include "app/session/scene_annotation.h"
#include "engine/image/image.h"
#include "engine/scene/overlay_style.h"
#include "engine/scene/point_style.h"

namespace graspscope {
class PictureRenderer;
}

namespace graspscope::app {

/// What the tool draws of the current frame: the capture's cloud (tinted, red where seen
/// through), the models' veils, their styles, and the capture's camera at `width`.
struct AnnotationDrawing {
  PointCloud cloud;
  OverlayPoints veil;
  ResolvedPointStyle points;
  ResolvedOverlayStyle overlay;
  PinholeIntrinsics camera;  ///< the capture's, scaled to the picture
};
/// `highlight`: an object drawn in a brighter veil (the selected one), −1 for none.
AnnotationDrawing annotationDrawing(const SceneAnnotation& annotation, int width, bool legends,
                                    int highlight = -1);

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
