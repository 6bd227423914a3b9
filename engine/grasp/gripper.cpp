// graspscope: engine/grasp/gripper.cpp
#include "engine/grasp/gripper.h"

namespace graspscope {
namespace {

// create_mesh_box(w, h, d): corners ordered (x, z, y) fastest-first, two triangles per face,
// in graspnetAPI's index order.
void addBox(TriangleMesh& mesh, double w, double h, double d, const Eigen::Vector3d& shift) {
  const int base = static_cast<int>(mesh.vertices.size());
  const double xs[8] = {0, w, 0, w, 0, w, 0, w};
  const double ys[8] = {0, 0, 0, 0, h, h, h, h};
  const double zs[8] = {0, 0, d, d, 0, 0, d, d};
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back(xs[i] + shift.x(), ys[i] + shift.y(), zs[i] + shift.z());
  static const int kTriangles[12][3] = {{4, 7, 5}, {4, 6, 7}, {0, 2, 4}, {2, 6, 4},
                                        {0, 1, 2}, {1, 3, 2}, {1, 5, 7}, {1, 7, 3},
                                        {2, 3, 7}, {2, 7, 6}, {0, 4, 1}, {1, 4, 5}};
  for (const auto& t : kTriangles)
    mesh.triangles.emplace_back(base + t[0], base + t[1], base + t[2]);
}

// The four boxes in the gripper frame, before the grasp pose is applied.
TriangleMesh localGripper(double width, double depth, const DrawingGripper& s) {
  TriangleMesh m;
  const double fw = s.fingerWidth, db = s.depthBase, h = s.height;
  addBox(m, depth + db + fw, fw, h, {-(db + fw), -(width / 2 + fw), -h / 2});    // left finger
  addBox(m, depth + db + fw, fw, h, {-(db + fw), width / 2, -h / 2});            // right finger
  addBox(m, fw, width, h, {-(fw + db), -width / 2, -h / 2});                     // palm
  addBox(m, s.tailLength, fw, h, {-(s.tailLength + fw + db), -fw / 2, -h / 2});  // tail
  return m;
}

}  // namespace

TriangleMesh gripperMesh(const Grasp& g, const DrawingGripper& spec,
                         const std::optional<Eigen::Vector3d>& color) {
  TriangleMesh m = localGripper(g.width, g.depth, spec);
  for (auto& v : m.vertices)
    v = g.rotation * v + g.translation;
  const Eigen::Vector3d c = color ? *color : Eigen::Vector3d(g.score, 0.0, 1.0 - g.score);
  m.colors.assign(m.vertices.size(), c);
  return m;
}

GripperTemplate gripperTemplate(const DrawingGripper& spec) {
  const TriangleMesh at00 = localGripper(0, 0, spec), at10 = localGripper(1, 0, spec),
                     at01 = localGripper(0, 1, spec);
  GripperTemplate t;
  for (std::size_t i = 0; i < at00.vertices.size(); ++i) {
    t.base.push_back(at00.vertices[i].cast<float>());
    t.perWidth.push_back((at10.vertices[i] - at00.vertices[i]).cast<float>());
    t.perDepth.push_back((at01.vertices[i] - at00.vertices[i]).cast<float>());
  }
  t.triangles = at00.triangles;
  return t;
}

}  // namespace graspscope
