// graspscope: app/session/explain_picture.cpp
#include "app/session/explain_picture.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "engine/camera/view_fit.h"
#include "engine/color/colormap.h"
#include "engine/core/error.h"
#include "engine/eval/verdict_category.h"
#include "engine/grasp/gripper.h"
#include "engine/scene/grasp_style.h"
#include "engine/scene/overlay_style.h"
#include "io/formats/grasp_files.h"
#include "io/formats/png_io.h"
#include "viewer/picture_renderer.h"

namespace graspscope::app {
namespace {

using V3 = Eigen::Vector3f;

// Palette ids of the overlay points, as the window's grasp inspector uses them.
constexpr int kInnerId = 1, kFirstPartId = 2;
constexpr std::size_t kMaxHitBalls = 4000;
const V3 kObjectColor{0.80f, 0.68f, 0.52f};
const V3 kContactColor{1.0f, 0.95f, 0.35f};
const V3 kNormalColor{0.45f, 0.75f, 1.0f};
const V3 kClosesColor{0.20f, 0.80f, 0.30f};
const V3 kOpenColor{0.90f, 0.25f, 0.20f};
const V3 kLineColor{0.95f, 0.95f, 0.95f};

Rgb8 sourceColor(int source, int object) {
  if (source < 0) return {96, 96, 104};          // table
  if (source == object) return {205, 175, 135};  // the grasp's object
  return {140, 150, 175};                        // other objects
}

// A square rod from a to b: the evaluator's box edges and the closing line.
Mesh rodMesh(const V3& a, const V3& b, float half) {
  Mesh m;
  const V3 d = b - a;
  if (!(d.norm() > 0)) return m;
  const V3 u = d.normalized().unitOrthogonal() * half, w = d.normalized().cross(u);
  for (const V3* end : {&a, &b})
    for (const V3& c : {V3(u + w), V3(u - w), V3(-u - w), V3(-u + w)})
      m.vertices.push_back(*end + c);
  for (int s = 0; s < 4; ++s) {
    const int p = s, q = (s + 1) % 4;
    m.triangles.emplace_back(p, q, 4 + q);
    m.triangles.emplace_back(p, 4 + q, 4 + p);
  }
  m.triangles.emplace_back(0, 2, 1);
  m.triangles.emplace_back(0, 3, 2);
  m.triangles.emplace_back(4, 5, 6);
  m.triangles.emplace_back(4, 6, 7);
  return m;
}

// The 12 edges of a box given in gripper coordinates (x approach, y closing, z height).
Mesh boxEdges(const Grasp& g, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, float half) {
  Mesh m;
  const auto corner = [&](int i) {
    const Eigen::Vector3d q((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                            (i & 4) ? hi.z() : lo.z());
    return (g.rotation * q + g.translation).cast<float>().eval();
  };
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) m.append(rodMesh(corner(i), corner(i | bit), half));
  return m;
}

// The evaluator's collision boxes (collision_detection's left, right and bottom masks).
std::array<Mesh, 3> collisionBoxes(const Grasp& g, const EvalOptions& o, float half) {
  const double w = g.width, d = g.depth, h = o.height / 2, fw = o.fingerWidth, b = o.depthBase;
  return {boxEdges(g, {-b, -(w / 2 + fw), -h}, {d, -w / 2, h}, half),
          boxEdges(g, {-b, w / 2, -h}, {d, w / 2 + fw, h}, half),
          boxEdges(g, {-(b + fw), -(w / 2 + fw), -h}, {-b, w / 2 + fw, h}, half)};
}

// The cone of a contact opens away from the other contact, around the normal turned that way,
// so the closing line, extended past the contact, runs inside it exactly when α ≤ atan μ.
V3 outward(const Eigen::Vector3d& n, const Eigen::Vector3d& self, const Eigen::Vector3d& other) {
  return (n.dot(self - other) >= 0 ? n : -n).cast<float>();
}

std::string fmt(const char* f, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

struct Drawing {
  OverlayPoints points;
  std::vector<OverlayMesh> meshes;
  LegendSpec legend;
  std::vector<Eigen::Vector3d> content;  // what the view must show whole
};

void addContacts(const ExplainedGrasp& x, Drawing& d) {
  const GraspEvalVerdict& v = x.explanation.verdict;
  const bool both = v.contact1.allFinite() && v.contact2.allFinite();
  const Eigen::Vector3d contacts[2] = {v.contact1, v.contact2}, normals[2] = {v.normal1, v.normal2};
  const double mu = x.explanation.minMu ? *x.explanation.minMu : kEvalFrictions.back();
  const V3 coneColor = x.explanation.minMu ? kClosesColor : kOpenColor;
  for (int k = 0; k < 2; ++k) {
    if (!contacts[k].allFinite()) continue;
    const V3 p = contacts[k].cast<float>();
    d.meshes.push_back({makeSphereMesh(p, 0.0025f), kContactColor});
    d.content.push_back(contacts[k]);
    if (!normals[k].allFinite() || !both) continue;
    const V3 out = outward(normals[k], contacts[k], contacts[1 - k]);
    d.meshes.push_back({makeArrowMesh(p, p + 0.03f * out, 0.0007f), kNormalColor});
    d.meshes.push_back(
        {makeConeMesh(p, out, static_cast<float>(std::atan(mu)), 0.016f), coneColor});
    d.content.push_back((p + 0.03f * out).cast<double>());
  }
  if (both) {  // the line between the contacts, extended through both cones
    const V3 a = v.contact1.cast<float>(), b = v.contact2.cast<float>(), dir = (b - a).normalized();
    d.meshes.push_back({rodMesh(a - 0.022f * dir, b + 0.022f * dir, 0.0005f), kLineColor});
    d.legend.swatches.push_back({"line between the contacts", kLineColor});
  } else {  // the path of the jaws, where a contact was looked for
    const Grasp& g = x.explanation.evaluated;
    const Eigen::Vector3d c = g.translation + g.rotation.col(0) * g.depth;
    const Eigen::Vector3d half = g.rotation.col(1) * (g.width / 2);
    d.meshes.push_back(
        {rodMesh((c - half).cast<float>(), (c + half).cast<float>(), 0.0005f), kLineColor});
    d.legend.swatches.push_back({"path of the jaws", kLineColor});
  }
  if (v.contact1.allFinite() || v.contact2.allFinite())
    d.legend.swatches.push_back({"contact", kContactColor});
  if (both) d.legend.swatches.push_back({"surface normal", kNormalColor});
  if (both)
    d.legend.swatches.push_back(
        {x.explanation.minMu ? fmt("cone at mu %.1f: closes", mu) : "cone at mu 1.2: no closure",
         coneColor});
}

std::string points(int n) {
  return std::to_string(n) + (n == 1 ? " point" : " points");
}

Drawing explanationDrawing(const ExplainedGrasp& x) {
  const GraspExplanation& e = x.explanation;
  const GraspEvalVerdict& v = e.verdict;
  Drawing d;
  d.legend.colormap = ColormapId::Categorical;
  EvalOptions o;  // the evaluator's gripper (collision boxes)
  if (!x.objectMesh.triangles.empty()) {
    d.meshes.push_back({x.objectMesh, kObjectColor});
    d.legend.swatches.push_back({"object " + std::to_string(v.modelId), kObjectColor});
  }
  if (v.stage == EvalStage::Evaluated) {
    const std::array<Mesh, 3> boxes = collisionBoxes(e.evaluated, o, 0.00035f);
    for (int part = 0; part < 3; ++part)
      d.meshes.push_back({boxes[static_cast<std::size_t>(part)],
                          colormap(ColormapId::Categorical).category(kFirstPartId + part)});
    for (const Eigen::Vector3d& p : e.innerPoints) {
      d.points.positions.push_back(p.cast<float>());
      d.points.values.push_back(static_cast<float>(kInnerId));
    }
    const int counts[3] = {v.leftPoints, v.rightPoints, v.bottomPoints};
    // Hits as small balls, not sprites: they lie on surfaces (the object's mesh among them)
    // that would hide a sprite's centre.
    std::array<Mesh, 3> balls;
    for (std::size_t k = 0; k < e.hits.size() && k < kMaxHitBalls; ++k)
      balls[static_cast<std::size_t>(e.hits[k].part)].append(
          makeSphereMesh(e.hits[k].point.cast<float>(), 0.003f, 6, 10));
    for (int part = 0; part < 3; ++part)
      d.meshes.push_back({balls[static_cast<std::size_t>(part)],
                          colormap(ColormapId::Categorical).category(kFirstPartId + part)});
    d.legend.colormap = ColormapId::Categorical;
    d.legend.categories = {kInnerId, kFirstPartId, kFirstPartId + 1, kFirstPartId + 2};
    d.legend.categoryNames = {points(v.innerPoints) + " between the fingers" +
                                  (v.outcome == EvalOutcome::Empty ? " (empty)" : ""),
                              "left finger: " + points(counts[0]),
                              "right finger: " + points(counts[1]), "palm: " + points(counts[2])};
    if (v.outcome != EvalOutcome::Collision && v.outcome != EvalOutcome::Empty) addContacts(x, d);
  }
  d.legend.title =
      "row " + std::to_string(e.row) +
      (v.rank >= 0 ? ", rank " + std::to_string(v.rank + 1) : std::string()) + ": " +
      (v.stage == EvalStage::Evaluated ? evalOutcomeName(v.outcome) : evalStageName(v.stage));
  return d;
}

ViewSpec sideView(const Grasp& g, int width, int height) {
  // Along the gripper's height axis, from the side of the frame's camera (the origin), tilted
  // 30° up the approach so the palm reads as nearer: fingers point down the picture.
  const Eigen::Vector3d x = g.rotation.col(0), z = g.rotation.col(2);
  const Eigen::Vector3d side = z.dot(-g.translation) >= 0 ? z : -z;
  const Eigen::Vector3d dir = (std::cos(0.52) * side - std::sin(0.52) * x).normalized();
  ViewSpec v;
  v.width = width;
  v.height = height;
  v.target = g.translation + g.rotation * Eigen::Vector3d(g.depth / 2, 0, 0);
  v.eye = v.target + 0.6 * dir;
  v.up = -x;
  v.fovYDeg = 20;
  v.zNear = 0.05;
  v.zFar = 3;
  return v;
}

}  // namespace

ImageRgba8 renderExplanation(PictureRenderer& renderer, const ExplainedGrasp& x, int width,
                             int height, bool legends) {
  if (width < 64 || width > 4096 || height < 64 || height > 4096)
    throw Error("the picture must be 64–4096 pixels wide and high, not " + std::to_string(width) +
                "×" + std::to_string(height));
  const GraspExplanation& e = x.explanation;
  PointCloud cloud;
  const int object = e.verdict.object;
  for (std::size_t k = 0; k < x.scenePoints.size(); ++k) {
    if (x.sceneSource[k] == object && !x.objectMesh.triangles.empty()) continue;  // the mesh
    cloud.positions.push_back(x.scenePoints[k].cast<float>());
    cloud.colors.push_back(sourceColor(x.sceneSource[k], object));
  }
  Drawing d = explanationDrawing(x);

  // The gripper, thin, so that the points inside its boxes stay visible; the grasp that
  // suppressed it (NMS) beside it in the flagged colour.
  GraspGroup grasps{e.evaluated};
  std::vector<bool> flagged{false};
  std::vector<float> values{static_cast<float>(verdictCategory(e.verdict))};
  if (e.suppressedBy >= 0) {
    grasps.push_back(e.suppressor);
    flagged.push_back(true);
    values.push_back(values.front());
  }
  DrawingGripper thin = io::defaultGripperSpec().drawing;
  thin.height = 0.002;
  thin.fingerWidth = 0.001;
  for (const Grasp& g : grasps) {
    const double w = g.width / 2 + 0.01;
    for (const Eigen::Vector3d& q :
         {Eigen::Vector3d(-0.04, -w, 0), Eigen::Vector3d(-0.04, w, 0),
          Eigen::Vector3d(g.depth, -w, 0), Eigen::Vector3d(g.depth, w, 0)})
      d.content.push_back(g.rotation * q + g.translation);
  }
  GraspStyle gs;
  gs.colormap = ColormapId::Verdict;
  gs.title = "verdict";
  if (e.apContribution > 0 || e.apLost > 0)
    gs.title = fmt("verdict: earned %.2f, lost %.2f AP", e.apContribution * 100, e.apLost * 100);
  gs.flaggedLabel = "suppressed it (row " + std::to_string(e.suppressedBy) + ")";
  for (int c = 0; c < kVerdictCategoryCount; ++c)
    gs.categoryNames.push_back(verdictCategoryName(static_cast<VerdictCategory>(c)));
  gs.legend = legends;
  const ResolvedGraspStyle grasp = resolveGraspStyle(grasps, flagged, gs, &values);

  ResolvedPointStyle points;
  points.style.source = ColorSource::Rgb;
  points.style.pointSize = 3.f;
  ResolvedOverlayStyle overlay;
  overlay.colormap = ColormapId::Categorical;
  overlay.pointSize = 7.f;
  if (legends) overlay.legend = d.legend;

  PictureStyle style;
  style.legendPlacement = LegendPlacement::RightColumn;
  style.background = {0.11f, 0.11f, 0.13f};
  renderer.setCloud(cloud);
  renderer.setGrasps(grasps, flagged, thin, &values);
  renderer.setOverlay(d.points, {}, d.meshes);
  const ViewSpec camera = sideView(e.evaluated, width, height);
  const std::vector<PixelRect> panels =
      renderer.layoutLegends(&points, style, camera, &grasp, &overlay);
  PixelRect area{0, 0, static_cast<float>(width), static_cast<float>(height)};
  for (const PixelRect& r : panels)
    area.x1 = std::min(area.x1, r.x0);
  const ViewSpec view = fitViewToContent(camera, d.content, area, 0.06);
  return renderer.render(&points, style, view, &grasp, &overlay);
}

void writeExplanationPicture(const ExplainedGrasp& explained, const std::string& png, int width,
                             int height) {
  PictureRenderer renderer;
  io::writePng(png, renderExplanation(renderer, explained, width, height));
}

}  // namespace graspscope::app
