// graspscope: viewer/ui/viewer_panels.h — the window's panels, drawn with Dear ImGui from a
// ViewerModel. They only read the model and write its settings and requests.
#pragma once

#include "engine/scene/viewer_model.h"

namespace graspscope::ui {

/// Draws every panel for this frame (inside ImGui::NewFrame/Render).
void drawViewerPanels(ViewerModel& model);

// The parts, one file each.
void drawViewSection(ViewerModel& model);
void drawColourSection(ViewerModel& model);
void drawGraspSection(ViewerModel& model);
void drawAnnotationSection(ViewerModel& model);
/// The inspector window; the caller has set its position and size constraints.
void drawInspectorWindow(ViewerModel& model, int imguiWindowFlags);
/// A view sphere turned like the scene: discs coloured by value, the best view ringed, the
/// chosen one marked; returns the view clicked, or -1.
int drawLandscapeSphere(const LandscapeSphere& sphere, int chosen,
                        const Eigen::Matrix3d& cameraRotation, float size);
void drawAngleDepthTable(const AngleDepthTable& table);
/// annotate-scene's panels (model.poses is set), drawn instead of the viewer's.
void drawPoseAnnotationPanels(ViewerModel& model);

}  // namespace graspscope::ui
