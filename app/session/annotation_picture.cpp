// graspscope: app/session/annotation_picture.cpp
#include "app/session/annotation_picture.h"

#include <algorithm>
#include <filesystem>

#include "app/session/request_parsing.h"
#include "engine/camera/view_spec.h"
#include "engine/color/colormap.h"
#include "engine/core/error.h"
#include "engine/geometry/mesh_sampling.h"
#include "engine/scene/overlay_style.h"
#include "io/formats/png_io.h"
#include "viewer/picture_renderer.h"

namespace graspscope::app {
namespace {

const Rgb8 kConflict{235, 45, 45};

Rgb8 blend(Rgb8 a, const Eigen::Vector3f& b, float t) {
  const auto mix = [&](std::uint8_t x, float y) {
    return static_cast<std::uint8_t>(std::clamp((1 - t) * x + t * 255.f * y, 0.f, 255.f));
  };
  return {mix(a.r, b.x()), mix(a.g, b.y()), mix(a.b, b.z())};
}

}  // namespace

AnnotationDrawing annotationDrawing(const SceneAnnotation& a, int width, bool legends,
                                    int highlight) {
  const RgbdFrame& f = a.capture();
  if (width < 64 || width > 4096)
    throw Error("the picture must be 64-4096 pixels wide, not " + std::to_string(width));
  const PosedSceneImages images = a.images();
  const std::vector<PosedMesh> meshes = a.posedMeshes();
  const Colormap& palette = colormap(ColormapId::Categorical);
  AnnotationDrawing d;
  // The capture as the camera saw it; explained pixels tinted, seen-through ones red.
  PointCloud& cloud = d.cloud;
  const auto& k = f.intrinsics;
  for (std::size_t i = 0; i < f.pixelCount(); ++i) {
    if (!f.depth[i] || (!f.mask.empty() && !f.mask[i])) continue;
    const double z = f.depth[i] / f.factorDepth;
    const double u = double(i % f.width), v = double(i / f.width);
    cloud.positions.emplace_back(float((u - k.cx) * z / k.fx), float((v - k.cy) * z / k.fy),
                                 float(z));
    Rgb8 c = f.color.empty() ? Rgb8{150, 150, 150} : f.color[i];
    if (images.conflict[i]) {
      c = kConflict;
    } else if (images.object[i] >= 0) {
      c = blend(c, palette.category(images.object[i] + 1), 0.45f);
    }
    cloud.colors.push_back(c);
  }
  // Each model as a veil of its surface points: the capture shows through.
  OverlayPoints& veil = d.veil;
  for (std::size_t o = 0; o < meshes.size(); ++o) {
    const Eigen::Matrix4d& t = meshes[o].toCamera;
    for (const auto& s : sampleSurfaceEven(*meshes[o].mesh, 0.006f, 1)) {
      const Eigen::Vector3d p =
          t.topLeftCorner<3, 3>() * s.point.cast<double>() + t.topRightCorner<3, 1>();
      const Eigen::Vector3d n = t.topLeftCorner<3, 3>() * s.normal.cast<double>();
      if (n.dot(p) >= 0) continue;  // the far side would clutter the veil
      veil.positions.push_back(p.cast<float>());
      veil.values.push_back(static_cast<float>(o + 1));
      if (static_cast<int>(o) == highlight) {  // the selected object's veil twice as dense
        veil.positions.push_back((p + 0.002 * n.normalized()).cast<float>());
        veil.values.push_back(static_cast<float>(o + 1));
      }
    }
  }
  const double scale = double(width) / f.width;
  PinholeIntrinsics& view = d.camera;
  view = k;
  view.fx *= scale, view.fy *= scale, view.cx *= scale, view.cy *= scale;
  view.width = width;
  view.height = std::max(64, static_cast<int>(std::lround(f.height * scale)));
  ResolvedPointStyle& points = d.points;
  points.style.source = ColorSource::Rgb;
  points.style.pointSize = static_cast<float>(std::max(2.0, 2.0 * scale + 0.5));
  ResolvedOverlayStyle& overlay = d.overlay;
  overlay.colormap = ColormapId::Categorical;
  overlay.pointSize = static_cast<float>(std::max(2.0, 2.5 * scale));
  if (legends) {
    LegendSpec legend;
    legend.colormap = ColormapId::Categorical;
    const auto issues = a.issues();
    legend.title = "scene " + std::to_string(a.request().scene) + ", frame " +
                   std::to_string(a.frame()) + ": " + std::to_string(meshes.size()) + " object" +
                   (meshes.size() == 1 ? "" : "s") +
                   (issues.empty() ? "" : ", " + std::to_string(issues.size()) + " flagged");
    for (std::size_t o = 0; o < meshes.size(); ++o) {
      legend.categories.push_back(static_cast<int>(o + 1));
      std::string name = std::to_string(o) + ": " + a.modelName(meshes[o].modelId);
      for (const auto& issue : issues)
        if (issue.object == o) name += " (" + issue.what + ")";
      legend.categoryNames.push_back(name);
    }
    legend.swatches.push_back(
        {"seen through a mesh (pose off)",
         Eigen::Vector3f(kConflict.r / 255.f, kConflict.g / 255.f, kConflict.b / 255.f)});
    overlay.legend = legend;
  }
  return d;
}

ImageRgba8 renderSceneAnnotation(PictureRenderer& renderer, const SceneAnnotation& a, int width,
                                 bool legends) {
  const AnnotationDrawing d = annotationDrawing(a, width, legends);
  PictureStyle style;
  style.legendPlacement = LegendPlacement::RightColumn;
  renderer.setCloud(d.cloud);
  renderer.setGrasps({}, {}, {}, nullptr);
  renderer.setOverlay(d.veil, {}, {});
  return renderer.render(&d.points, style, sensorView(d.camera), nullptr, &d.overlay);
}

void checkAnnotationPicturePath(const std::string& dataset, const std::string& png) {
  checkOutputPath(png, {}, ".png");
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(dataset, ec);
  const fs::path out = fs::weakly_canonical(fs::absolute(png, ec), ec);
  const auto rel = out.lexically_relative(root);
  if (!rel.empty() && *rel.begin() != "..")
    throw Error(png, "lies inside the dataset " + dataset +
                         ": write pictures elsewhere, so no dataset file is ever replaced");
}

void writeSceneAnnotationPicture(const SceneAnnotation& a, const std::string& png, int width) {
  checkAnnotationPicturePath(a.request().dataset, png);
  PictureRenderer renderer;
  io::writePng(png, renderSceneAnnotation(renderer, a, width));
}

}  // namespace graspscope::app
