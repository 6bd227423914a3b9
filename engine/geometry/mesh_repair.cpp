// graspscope: engine/geometry/mesh_repair.cpp
#include "engine/geometry/mesh_repair.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

namespace graspscope {
namespace {

struct DisjointSet {
  std::vector<int> parent;
  explicit DisjointSet(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x)
      x = parent[static_cast<std::size_t>(x)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  }
  void join(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

}  // namespace

std::size_t connectedComponents(const Mesh& mesh) {
  DisjointSet sets(mesh.vertices.size());
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles) {
    sets.join(t[0], t[1]);
    sets.join(t[1], t[2]);
    for (int k = 0; k < 3; ++k)
      used[static_cast<std::size_t>(t[k])] = true;
  }
  std::set<int> roots;
  for (std::size_t v = 0; v < used.size(); ++v)
    if (used[v]) roots.insert(sets.find(static_cast<int>(v)));
  return roots.size();
}

MeshRepairReport repairMesh(Mesh& mesh) {
  MeshRepairReport r;
  // Weld vertices at exactly the same position (an STL's or a split mesh's seams).
  std::map<std::tuple<float, float, float>, int> first;
  std::vector<int> remap(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Eigen::Vector3f& p = mesh.vertices[v];
    const auto [it, fresh] = first.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(v));
    remap[v] = it->second;
    r.welded += fresh ? 0 : 1;
  }
  std::vector<Eigen::Vector3i> kept;
  std::set<std::array<int, 3>> seen;
  for (Eigen::Vector3i t : mesh.triangles) {
    for (int k = 0; k < 3; ++k)
      t[k] = remap[static_cast<std::size_t>(t[k])];
    const Eigen::Vector3f a = mesh.vertices[static_cast<std::size_t>(t[0])],
                          b = mesh.vertices[static_cast<std::size_t>(t[1])],
                          c = mesh.vertices[static_cast<std::size_t>(t[2])];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !((b - a).cross(c - a).norm() > 0)) {
      ++r.degenerate;
      continue;
    }
    std::array<int, 3> key{t[0], t[1], t[2]};
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) {
      ++r.duplicates;
      continue;
    }
    kept.push_back(t);
  }
  // Drop the vertices nothing uses, keeping the order of the rest.
  std::vector<int> index(mesh.vertices.size(), -1);
  for (const auto& t : kept)
    for (int k = 0; k < 3; ++k)
      index[static_cast<std::size_t>(t[k])] = 0;
  std::vector<Eigen::Vector3f> vertices;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (index[v] == 0) {
      index[v] = static_cast<int>(vertices.size());
      vertices.push_back(mesh.vertices[v]);
    }
  r.unused = mesh.vertices.size() - vertices.size() - r.welded;
  for (auto& t : kept)
    for (int k = 0; k < 3; ++k)
      t[k] = index[static_cast<std::size_t>(t[k])];
  mesh.vertices = std::move(vertices);
  mesh.triangles = std::move(kept);
  r.components = connectedComponents(mesh);
  r.watertight = isWatertight(mesh);
  return r;
}

}  // namespace graspscope
