// graspscope: io/formats/mesh_readers.cpp
#include "io/formats/mesh_readers.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"
#include "io/formats/mesh_files.h"

namespace graspscope::io {
namespace {

std::string lower(std::string s) {
  for (char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Bytes of a PLY scalar type, 0 for an unknown one.
int plySize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

struct PlyProperty {
  std::string name, type, countType;  ///< countType set for a list
  bool list() const { return !countType.empty(); }
};
struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

// Reads one value of `type` at `p` (advancing it), from binary data in the file's byte order.
class BinaryCursor {
 public:
  BinaryCursor(const std::uint8_t* begin, const std::uint8_t* end, bool bigEndian,
               const std::string& path)
      : p_(begin), end_(end), big_(bigEndian), path_(path) {}
  double read(const std::string& type) {
    const int n = plySize(type);
    if (p_ + n > end_) throw Error(path_, "ends before its last element (truncated PLY)");
    std::uint8_t b[8];
    std::memcpy(b, p_, static_cast<std::size_t>(n));
    if (big_) std::reverse(b, b + n);
    p_ += n;
    if (type == "char" || type == "int8") return static_cast<std::int8_t>(b[0]);
    if (type == "uchar" || type == "uint8") return b[0];
    if (type == "short" || type == "int16") return get<std::int16_t>(b);
    if (type == "ushort" || type == "uint16") return get<std::uint16_t>(b);
    if (type == "int" || type == "int32") return get<std::int32_t>(b);
    if (type == "uint" || type == "uint32") return get<std::uint32_t>(b);
    if (type == "float" || type == "float32") return get<float>(b);
    return get<double>(b);
  }

 private:
  template <class T>
  static double get(const std::uint8_t* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  }
  const std::uint8_t* p_;
  const std::uint8_t* end_;
  bool big_;
  const std::string& path_;
};

void addPolygon(Mesh& m, const std::vector<long>& idx, std::size_t vertices,
                const std::string& path) {
  if (idx.size() < 3) return;  // a point or an edge holds no surface
  for (long i : idx)
    if (i < 0 || static_cast<std::size_t>(i) >= vertices)
      throw Error(
          path, "a face refers to vertex " + std::to_string(i) + " of " + std::to_string(vertices));
  for (std::size_t k = 1; k + 1 < idx.size(); ++k)
    m.triangles.emplace_back(static_cast<int>(idx[0]), static_cast<int>(idx[k]),
                             static_cast<int>(idx[k + 1]));
}

void checkFinite(const Mesh& m, const std::string& path) {
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    if (!m.vertices[i].allFinite())
      throw Error(path, "vertex " + std::to_string(i) + " has a coordinate that is not a number");
}

}  // namespace

Mesh readPlyMesh(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readFileBytes(path);
  const std::string text(bytes.begin(), bytes.end());
  const std::size_t headerEnd = text.find("end_header");
  if (text.rfind("ply", 0) != 0 || headerEnd == std::string::npos)
    throw Error(path, "is not a PLY file (no 'ply' ... 'end_header' header)");
  std::istringstream header(text.substr(0, headerEnd));
  std::string line, format;
  std::vector<PlyElement> elements;
  std::getline(header, line);
  while (std::getline(header, line)) {
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key == "format") {
      w >> format;
    } else if (key == "element") {
      PlyElement e;
      w >> e.name >> e.count;
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throw Error(path, "a PLY property comes before any element");
      PlyProperty p;
      w >> p.type;
      if (p.type == "list") w >> p.countType >> p.type;
      w >> p.name;
      if (!plySize(p.type) || (p.list() && !plySize(p.countType)))
        throw Error(path, "PLY property '" + p.name + "' has an unknown type '" + p.type + "'");
      elements.back().properties.push_back(p);
    }
  }
  const bool ascii = format == "ascii";
  // Counts a file cannot hold are refused before anything is allocated: every record takes at
  // least its scalars' bytes (binary) or one character per value plus a separator (ASCII).
  std::size_t needed = 0;
  for (const PlyElement& e : elements) {
    if (e.count > 0 && e.properties.empty())
      throw Error(path, "PLY element '" + e.name + "' has " + std::to_string(e.count) +
                            " records but no properties");
    std::size_t record = 0;
    for (const PlyProperty& p : e.properties)
      record += ascii ? 2 : static_cast<std::size_t>(plySize(p.list() ? p.countType : p.type));
    if (e.count > (bytes.size() + 1) / std::max<std::size_t>(record, 1))
      throw Error(path, "PLY element '" + e.name + "' claims " + std::to_string(e.count) +
                            " records, more than the file's " + std::to_string(bytes.size()) +
                            " bytes can hold");
    needed += e.count * record;
  }
  if (needed > bytes.size() + 1)
    throw Error(path, "its PLY elements need more bytes than the file has (truncated PLY)");
  if (!ascii && format != "binary_little_endian" && format != "binary_big_endian")
    throw Error(path, "has an unknown PLY format '" + format + "'");
  const auto face = std::find_if(elements.begin(), elements.end(),
                                 [](const PlyElement& e) { return e.name == "face"; });
  if (face == elements.end() || face->count == 0)
    throw Error(path, "has no faces: a point cloud, not a mesh (label-object needs triangles)");
  std::size_t body = text.find('\n', headerEnd);
  if (body == std::string::npos) throw Error(path, "ends after its PLY header");
  ++body;
  Mesh m;
  std::istringstream asciiBody(ascii ? text.substr(body) : std::string());
  BinaryCursor cursor(bytes.data() + body, bytes.data() + bytes.size(),
                      format == "binary_big_endian", path);
  const auto value = [&](const std::string& type) {
    if (!ascii) return cursor.read(type);
    std::string token;
    if (!(asciiBody >> token)) throw Error(path, "ends before its last element (truncated PLY)");
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);  // takes nan and inf, as written
    if (end == token.c_str() || *end)
      throw Error(path, "has '" + token + "' where a PLY value should be");
    return v;
  };
  std::size_t vertexCount = 0;
  for (const PlyElement& e : elements) {
    for (std::size_t i = 0; i < e.count; ++i) {
      Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
      std::vector<long> idx;
      for (const PlyProperty& p : e.properties) {
        if (p.list()) {
          const double n = value(p.countType);
          if (!(n >= 0 && n < 1e6)) throw Error(path, "a PLY list has a bad length");
          std::vector<long> list(static_cast<std::size_t>(n));
          for (long& x : list)
            x = static_cast<long>(value(p.type));
          if (e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index"))
            idx = std::move(list);
          continue;
        }
        const double v = value(p.type);
        if (e.name == "vertex") {
          if (p.name == "x") xyz.x() = v;
          if (p.name == "y") xyz.y() = v;
          if (p.name == "z") xyz.z() = v;
        }
      }
      if (e.name == "vertex") m.vertices.push_back(xyz.cast<float>());
      if (e.name == "face") addPolygon(m, idx, vertexCount, path);
    }
    if (e.name == "vertex") vertexCount = m.vertices.size();
  }
  checkFinite(m, path);
  return m;
}

Mesh readStl(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readFileBytes(path);
  std::vector<Eigen::Vector3f> corners;
  // Binary when the size is exactly 84 + 50·count (an ASCII file starts "solid" too, sometimes).
  bool binary = false;
  if (bytes.size() >= 84) {
    std::uint32_t count;
    std::memcpy(&count, bytes.data() + 80, 4);
    binary = bytes.size() == 84 + 50ull * count;
  }
  if (binary) {
    const std::size_t count = (bytes.size() - 84) / 50;
    for (std::size_t t = 0; t < count; ++t)
      for (int k = 0; k < 3; ++k) {
        float v[3];
        std::memcpy(v, bytes.data() + 84 + 50 * t + 12 + 12 * k, 12);
        corners.emplace_back(v[0], v[1], v[2]);
      }
  } else {
    const std::string text(bytes.begin(), bytes.end());
    if (lower(text.substr(0, 5)) != "solid")
      throw Error(path,
                  "is neither an ASCII STL ('solid ...') nor a binary one of a size "
                  "that matches its triangle count");
    std::istringstream in(text);
    std::string word;
    while (in >> word)
      if (lower(word) == "vertex") {
        Eigen::Vector3f v;
        if (!(in >> v.x() >> v.y() >> v.z()))
          throw Error(path, "has a 'vertex' without three numbers");
        corners.push_back(v);
      }
    if (corners.size() % 3)
      throw Error(path, "has " + std::to_string(corners.size()) +
                            " vertices, not three per facet (truncated STL?)");
  }
  for (std::size_t i = 0; i < corners.size(); ++i)  // before welding: NaN breaks the map
    if (!corners[i].allFinite())
      throw Error(path,
                  "facet " + std::to_string(i / 3) + " has a coordinate that is not a number");
  // Weld identical corners so the facets share vertices (edges, watertightness, SDF sign).
  Mesh m;
  std::map<std::tuple<float, float, float>, int> index;
  for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
    int id[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& c = corners[t + static_cast<std::size_t>(k)];
      const auto [it, fresh] =
          index.try_emplace({c.x(), c.y(), c.z()}, static_cast<int>(m.vertices.size()));
      if (fresh) m.vertices.push_back(c);
      id[k] = it->second;
    }
    m.triangles.emplace_back(id[0], id[1], id[2]);
  }
  checkFinite(m, path);
  return m;
}

Mesh readMeshFile(const std::string& path) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (!std::filesystem::exists(path)) throw Error(path, "does not exist");
  if (ext == ".obj") return readObj(path);
  if (ext == ".ply") return readPlyMesh(path);
  if (ext == ".stl") return readStl(path);
  throw Error(
      path, "is not a mesh graspscope reads (.obj, .ply or .stl), its extension is '" + ext + "'");
}

}  // namespace graspscope::io
