// graspscope: io/formats/intrinsics_file.cpp
#include "io/formats/intrinsics_file.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"
#include "io/formats/json_text.h"
#include "io/formats/mat_file.h"
#include "io/formats/npy.h"

namespace graspscope::io {
namespace {

using Matrix = std::array<double, 9>;  // row-major

PinholeIntrinsics fromMatrix(const Matrix& m, const std::string& path) {
  for (double v : m)
    if (!std::isfinite(v))
      throw Error(path, "the intrinsic matrix holds a value that is not finite");
  if (m[1] != 0 || m[3] != 0 || m[6] != 0 || m[7] != 0 || m[8] != 1) {
    std::ostringstream os;
    os << "is not a pinhole intrinsic matrix [fx 0 cx; 0 fy cy; 0 0 1]: its entries are";
    for (double v : m)
      os << ' ' << v;
    throw Error(path, os.str());
  }
  PinholeIntrinsics k{m[0], m[4], m[2], m[5], 0, 0};
  if (!(k.fx > 0) || !(k.fy > 0)) {
    std::ostringstream os;
    os << "has fx=" << k.fx << ", fy=" << k.fy << ": focal lengths must be positive";
    throw Error(path, os.str());
  }
  return k;
}

Matrix matrixFromJson(const nlohmann::json& j, const std::string& path, const std::string& key) {
  const nlohmann::json& v = j.is_object() && j.contains("data") ? j.at("data") : j;
  std::vector<double> flat;
  if (!v.is_array()) throw Error(path, "\"" + key + "\" is not a 3x3 matrix");
  for (const auto& row : v) {
    if (row.is_array()) {
      if (row.size() != 3) throw Error(path, "\"" + key + "\" has a row that is not 3 numbers");
      for (const auto& x : row)
        flat.push_back(x.get<double>());
    } else {
      flat.push_back(row.get<double>());
    }
  }
  if (flat.size() != 9)
    throw Error(path, "\"" + key + "\" holds " + std::to_string(flat.size()) +
                          " numbers; a 3x3 matrix holds 9");
  Matrix m;
  std::copy(flat.begin(), flat.end(), m.begin());
  return m;
}

IntrinsicsFile fromJson(const nlohmann::json& j, const std::string& path) {
  return readJsonDocument(path, "intrinsics file", [&] {
    if (!j.is_object()) throw Error(path, "is not a JSON object of intrinsics");
    IntrinsicsFile out;
    bool found = false;
    for (const char* key : {"K", "k", "camera_matrix", "intrinsic_matrix"})
      if (j.contains(key)) {
        out.intrinsics = fromMatrix(matrixFromJson(j.at(key), path, key), path);
        found = true;
        break;
      }
    if (!found) {
      for (const char* key : {"fx", "fy", "cx", "cy"})
        if (!j.contains(key))
          throw Error(path, std::string("has no \"") + key +
                                "\" (give fx, fy, cx, cy, or a 3x3 matrix as \"K\")");
      out.intrinsics = fromMatrix({j.at("fx").get<double>(), 0, j.at("cx").get<double>(), 0,
                                   j.at("fy").get<double>(), j.at("cy").get<double>(), 0, 0, 1},
                                  path);
    }
    // Image sizes as whole numbers in a sane range (a float or a huge value would not convert).
    const auto size = [&](const char* key) {
      const nlohmann::json& v = j.at(key);
      if (!v.is_number_integer() ||
          (v.is_number_unsigned() ? v.get<unsigned long long>() > 100000
                                  : v.get<long long>() < 1 || v.get<long long>() > 100000))
        throw Error(path, std::string("\"") + key + "\" must be a whole number of pixels");
      return static_cast<int>(v.get<long long>());
    };
    if (j.contains("width")) out.intrinsics.width = size("width");
    if (j.contains("height")) out.intrinsics.height = size("height");
    if (j.contains("depth_scale")) out.depthScale = j.at("depth_scale").get<double>();
    return out;
  });
}

}  // namespace

IntrinsicsFile parseIntrinsicsJson(const std::string& text, const std::string& source) {
  return fromJson(parseJson(text, source), source);
}

namespace {

IntrinsicsFile readMatIntrinsics(const std::string& path) {
  const MatFile mat(path);
  const MatArray k = mat.get("intrinsic_matrix");
  if (k.dims.size() != 2 || k.dims[0] != 3 || k.dims[1] != 3)
    throw Error(path, "intrinsic_matrix is " + k.describe() + "; expected 3x3");
  Matrix m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      m[static_cast<std::size_t>(3 * r + c)] = k.at(r, c);
  IntrinsicsFile out;
  out.intrinsics = fromMatrix(m, path);
  if (mat.has("factor_depth")) {
    const MatArray f = mat.get("factor_depth");
    if (f.count() != 1)
      throw Error(path, "factor_depth is " + f.describe() + "; expected a scalar");
    out.depthScale = f.values[0];
  }
  return out;
}

IntrinsicsFile readNpyIntrinsics(const std::string& path) {
  const NpyArray a = readNpy(path);
  if (a.shape != std::vector<std::size_t>{3, 3} || !a.isFloating())
    throw Error(path, "is " + a.describe() + "; an intrinsic matrix is (3, 3) floats");
  const auto v = a.toDouble();
  Matrix m;
  std::copy(v.begin(), v.end(), m.begin());
  IntrinsicsFile out;
  out.intrinsics = fromMatrix(m, path);
  return out;
}

}  // namespace

IntrinsicsFile readIntrinsicsFile(const std::string& path) {
  requireFile(path);
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".json") return fromJson(readJsonFile(path), path);
  if (ext == ".mat") return readMatIntrinsics(path);
  if (ext == ".npy") return readNpyIntrinsics(path);
  throw Error(path, "unknown intrinsics file type '" + ext +
                        "': expected .json (fx, fy, cx, cy or K), a GraspNet meta .mat or a "
                        "camK .npy");
}

}  // namespace graspscope::io
