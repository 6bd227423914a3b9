// graspscope: engine/scene/picture_settings.cpp
#include "engine/scene/picture_settings.h"

namespace graspscope {

bool isSignedDifference(const std::string& color) {
  return color == "error";
}

std::string defaultColormapFor(const std::string& color) {
  return isSignedDifference(color) ? "coolwarm" : "viridis";
}

DisplayState PictureSettings::toDisplayState() const {
  DisplayState d;
  d.color = color;
  d.colormap = colormap;
  d.range = range;
  if (pointSize > 0) d.pointSize = pointSize;
  d.legend = legend;
  d.hideBackground = hideBackground;
  d.background = background;
  d.nms = nms;
  d.collision = collision;
  d.showCollided = showCollided;
  d.top = top;
  if (perObject) d.perObject = perObject;
  if (graspColor == "friction") d.graspColor = graspColor;
  d.minScore = minScore;
  d.landscapeAt = landscapeAt;
  d.inspectGrasp = inspectGrasp;
  return d;
}

void PictureSettings::apply(const DisplayState& d) {
  if (d.color) color = *d.color;
  if (d.colormap) colormap = *d.colormap;
  if (d.range) range = d.range;
  if (d.pointSize) pointSize = *d.pointSize;
  if (d.legend) legend = *d.legend;
  if (d.hideBackground) hideBackground = *d.hideBackground;
  if (d.background) background = d.background;
  if (d.nms) nms = *d.nms;
  if (d.collision) collision = *d.collision;
  if (d.showCollided) showCollided = *d.showCollided;
  if (d.top) top = *d.top;
  if (d.perObject) perObject = *d.perObject;
  if (d.graspColor) graspColor = *d.graspColor;
  if (d.minScore) minScore = d.minScore;
  if (d.landscapeAt) landscapeAt = d.landscapeAt;
  if (d.inspectGrasp) inspectGrasp = d.inspectGrasp;
}

}  // namespace graspscope
