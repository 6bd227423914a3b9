// graspscope: io/formats/mesh_files.cpp
#include "io/formats/mesh_files.h"

#include <cstdio>
#include <cstring>
#include <sstream>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"

namespace graspscope::io {

void writeObj(const std::string& path, const Mesh& mesh, const std::string& comment) {
  std::string out = "# written by graspscope\n";
  if (!comment.empty()) out += "# " + comment + "\n";
  char buf[128];
  for (const auto& v : mesh.vertices) {
    std::snprintf(buf, sizeof buf, "v %.7g %.7g %.7g\n", v.x(), v.y(), v.z());
    out += buf;
  }
  for (const auto& t : mesh.triangles) {
    std::snprintf(buf, sizeof buf, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
    out += buf;
  }
  writeFileAtomic(path, out);
}

Mesh readObj(const std::string& path) {
  const auto bytes = readFileBytes(path);
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  Mesh m;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream ls(line);
    std::string kind;
    ls >> kind;
    if (kind == "v") {
      Eigen::Vector3f v;
      if (!(ls >> v.x() >> v.y() >> v.z()))
        throw Error(path, "line " + std::to_string(lineNo) + ": bad vertex");
      m.vertices.push_back(v);
    } else if (kind == "f") {
      std::vector<int> idx;
      for (std::string tok; ls >> tok;) {
        const int i = std::atoi(tok.c_str());  // "i", "i/t", "i/t/n", "i//n"
        const int resolved = i > 0 ? i - 1 : static_cast<int>(m.vertices.size()) + i;
        if (i == 0 || resolved < 0)
          throw Error(path, "line " + std::to_string(lineNo) + ": bad face index");
        idx.push_back(resolved);
      }
      if (idx.size() < 3)
        throw Error(path, "line " + std::to_string(lineNo) + ": a face needs 3 vertices");
      for (std::size_t k = 1; k + 1 < idx.size(); ++k)
        m.triangles.emplace_back(idx[0], idx[k], idx[k + 1]);
    }
  }
  for (const auto& t : m.triangles)
    if (t.maxCoeff() >= static_cast<int>(m.vertices.size()))
      throw Error(path, "a face refers to a vertex that does not exist");
  if (m.triangles.empty()) throw Error(path, "OBJ file has no faces");
  return m;
}

void writeModelPly(const std::string& path, const std::vector<Eigen::Vector3f>& points,
                   const std::vector<Eigen::Vector3f>& normals) {
  if (normals.size() != points.size()) throw Error(path, "points and normals differ in number");
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment graspscope synthetic object model\n";
  out += "element vertex " + std::to_string(points.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  out += "property float nx\nproperty float ny\nproperty float nz\nend_header\n";
  const std::size_t header = out.size();
  out.resize(header + points.size() * 24);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::memcpy(out.data() + header + 24 * i, points[i].data(), 12);
    std::memcpy(out.data() + header + 24 * i + 12, normals[i].data(), 12);
  }
  writeFileAtomic(path, out);
}

}  // namespace graspscope::io
