// graspscope: io/dataset/view_landscape.cpp
#include "io/dataset/view_landscape.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/core/error.h"
#include "engine/grasp/grasp_grid.h"
#include "io/formats/annotation_xml.h"
#include "io/formats/grasp_label_files.h"
#include "io/formats/npy_stream.h"

namespace graspscope::io {
namespace {
constexpr int kPerView = 12 * 4;
int flat(int labelView, int angle, int depth) {
  return labelView * kPerView + angle * 4 + depth;
}
}  // namespace

float ViewLandscape::score(int view, int angle, int depth) const {
  return scores[static_cast<std::size_t>(flat(viewIndex[view], angle, depth))];
}
float ViewLandscape::width(int view, int angle, int depth) const {
  return widths[static_cast<std::size_t>(flat(viewIndex[view], angle, depth))];
}
bool ViewLandscape::collides(int view, int angle, int depth) const {
  return collision[static_cast<std::size_t>(flat(viewIndex[view], angle, depth))] != 0;
}

ViewLandscape computeViewLandscape(const GraspNetLayout& layout, int scene,
                                   const std::string& camera, int frame,
                                   const Eigen::Vector3f& point, const ViewLandscapeOptions& o) {
  const std::vector<AnnotatedObject> objects =
      readAnnotations(layout.annotationPath(scene, camera, frame));
  ViewLandscape l;
  l.query = point;
  double best = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Matrix4d> poses;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    poses.push_back(objects[i].pose());
    const GraspLabelReader labels(layout.graspLabelPath(objects[i].objId));
    for (std::size_t k = 0; k < labels.points().size(); ++k) {
      const Eigen::Vector3d p = poses[i].topLeftCorner<3, 3>() * labels.points()[k].cast<double>() +
                                poses[i].topRightCorner<3, 1>();
      const double d = (p - point.cast<double>()).norm();
      if (d < best) {
        best = d;
        l.objectIndex = static_cast<int>(i);
        l.labelIndex = static_cast<int>(k);
        l.labelPoint = p.cast<float>();
      }
    }
  }
  if (l.objectIndex < 0) throw Error(layout.sceneDir(scene), "the scene has no label points");
  l.labelDistance = best;
  const std::size_t oi = static_cast<std::size_t>(l.objectIndex);
  l.modelId = objects[oi].objId;

  // The label point's 14,400 labels: stream the file up to its row.
  GraspLabelReader labels(layout.graspLabelPath(l.modelId));
  const Eigen::Vector3f own = labels.points()[static_cast<std::size_t>(l.labelIndex)];
  double spacing = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < labels.points().size(); ++k)
    if (k != static_cast<std::size_t>(l.labelIndex))
      spacing = std::min(spacing, double((labels.points()[k] - own).norm()));
  l.labelSpacing = std::isfinite(spacing) ? spacing : 0.0;
  std::vector<float> offsets, scores;
  std::vector<std::uint8_t> self;
  for (std::size_t skip = static_cast<std::size_t>(l.labelIndex); skip > 0;) {
    const std::size_t n = std::min<std::size_t>(skip, 64);
    labels.next(n, offsets, scores, self);
    skip -= n;
  }
  labels.next(1, offsets, scores, self);
  l.scores = scores;
  l.collision = self;
  l.widths.resize(scores.size());
  for (std::size_t i = 0; i < scores.size(); ++i)
    l.widths[i] = offsets[3 * i + 2];
  const std::string collisionPath = layout.collisionLabelPath(scene);
  if (o.sceneCollision && std::filesystem::exists(collisionPath)) {
    NpzMemberStream c(collisionPath, "arr_" + std::to_string(oi));
    std::vector<std::uint8_t> rows;
    if (l.labelIndex > 0) c.readRows(static_cast<std::size_t>(l.labelIndex), rows);
    c.readRows(1, rows);
    l.collision = rows;
  }
  // GSNet: collisions zeroed, views re-indexed by the object's rotation into the camera frame.
  std::vector<float> zeroed = l.scores;
  for (std::size_t i = 0; i < zeroed.size(); ++i)
    if (l.collision[i]) zeroed[i] = 0.f;
  l.views = generateViews(kNumViews, ViewPrecision::Float64);
  l.viewIndex = reindexViews(poses[oi].topLeftCorner<3, 3>(), l.views);
  l.graspness = viewGraspness(zeroed.data(), nullptr, l.viewIndex, o.friction, o.measure);
  l.bestView = static_cast<int>(std::max_element(l.graspness.begin(), l.graspness.end()) -
                                l.graspness.begin());
  return l;
}

std::string viewLandscapeJson(const ViewLandscape& l) {
  nlohmann::json j;
  j["version"] = 1;
  j["query"] = {l.query.x(), l.query.y(), l.query.z()};
  j["label_point"] = {l.labelPoint.x(), l.labelPoint.y(), l.labelPoint.z()};
  j["label_distance"] = l.labelDistance;
  j["label_spacing"] = l.labelSpacing;
  j["ground_truth_reach"] = l.reach();
  j["has_ground_truth"] = l.hasGroundTruth();
  j["object_index"] = l.objectIndex;
  j["model_id"] = l.modelId;
  j["label_index"] = l.labelIndex;
  j["best_view"] = l.bestView;
  nlohmann::json views = nlohmann::json::array();
  for (int v = 0; v < static_cast<int>(l.views.size()); ++v) {
    nlohmann::json mu = nlohmann::json::array(), width = nlohmann::json::array(),
                   col = nlohmann::json::array();
    for (int a = 0; a < 12; ++a) {
      nlohmann::json m4 = nlohmann::json::array(), w4 = nlohmann::json::array(),
                     c4 = nlohmann::json::array();
      for (int d = 0; d < 4; ++d) {
        m4.push_back(l.score(v, a, d));
        w4.push_back(l.width(v, a, d));
        c4.push_back(l.collides(v, a, d));
      }
      mu.push_back(m4);
      width.push_back(w4);
      col.push_back(c4);
    }
    views.push_back({{"direction", {l.views[v].x(), l.views[v].y(), l.views[v].z()}},
                     {"label_view", l.viewIndex[v]},
                     {"graspness", l.graspness[v]},
                     {"mu", mu},
                     {"width", width},
                     {"collision", col}});
  }
  j["views"] = views;
  return j.dump(1) + "\n";
}

}  // namespace graspscope::io
