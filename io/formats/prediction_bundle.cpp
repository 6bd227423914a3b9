// graspscope: io/formats/prediction_bundle.cpp
#include "io/formats/prediction_bundle.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "io/formats/npz.h"

namespace graspscope::io {
namespace {

// An array with its batch dimension (if any) resolved: `dims` without B, values of one sample.
struct Sample {
  std::vector<std::size_t> dims;
  std::vector<float> values;
};

Sample sampleOf(const ArraySource& z, const std::string& key, std::size_t rankWithoutBatch,
                int batch) {
  const NpyArray a = z.read(key);
  const std::string src = z.path() + "[" + key + "]";
  if (!a.isFloating() && a.dtype != DType::Int64 && a.dtype != DType::Int32)
    throw Error(src, "is " + a.describe() + "; expected numbers");
  Sample s;
  std::vector<float> all = a.toFloat();
  if (a.shape.size() == rankWithoutBatch) {
    s.dims = a.shape;
    s.values = std::move(all);
  } else if (a.shape.size() == rankWithoutBatch + 1) {
    const std::size_t b = a.shape[0];
    if (batch < 0 || static_cast<std::size_t>(batch) >= b)
      throw Error(src, "has batch size " + std::to_string(b) + "; there is no sample " +
                           std::to_string(batch));
    s.dims.assign(a.shape.begin() + 1, a.shape.end());
    const std::size_t per = all.size() / b;
    s.values.assign(all.begin() + static_cast<long>(per * batch),
                    all.begin() + static_cast<long>(per * (batch + 1)));
  } else {
    throw Error(src, "is " + a.describe() + "; expected " + std::to_string(rankWithoutBatch) +
                         " dimensions (" + std::to_string(rankWithoutBatch + 1) +
                         " with a batch dimension)");
  }
  return s;
}

void expectDims(const Sample& s, const std::vector<std::size_t>& want, const std::string& src,
                const std::string& why) {
  if (s.dims != want) {
    std::string got, exp;
    for (auto d : s.dims)
      got += (got.empty() ? "" : ", ") + std::to_string(d);
    for (auto d : want)
      exp += (exp.empty() ? "" : ", ") + std::to_string(d);
    throw Error(src, "has shape (" + got + ") but " + why + " needs (" + exp + ")");
  }
}

std::vector<Eigen::Vector3f> toPoints(const std::vector<float>& v) {
  std::vector<Eigen::Vector3f> p(v.size() / 3);
  for (std::size_t i = 0; i < p.size(); ++i)
    p[i] = Eigen::Vector3f(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return p;
}

}  // namespace

PredictionBundle readPredictionBundle(const std::string& path, int batch) {
  return readPredictionBundle(NpzReader(path), batch);
}

PredictionBundle readPredictionBundle(const ArraySource& z, int batch) {
  const std::string& path = z.path();
  PredictionBundle b;
  b.source = path;
  const auto src = [&](const char* key) { return path + "[" + key + "]"; };
  std::size_t n = 0, m = 0;
  if (z.has("point_clouds")) {
    const Sample s = sampleOf(z, "point_clouds", 2, batch);
    if (s.dims.size() != 2 || s.dims[1] != 3)
      expectDims(s, {s.dims[0], 3}, src("point_clouds"), "a cloud");
    b.points = toPoints(s.values);
    n = b.points.size();
  }
  if (z.has("objectness_score")) {
    const Sample s = sampleOf(z, "objectness_score", 2, batch);
    if (s.dims.size() != 2 || s.dims[0] != 2)
      throw Error(src("objectness_score"), "must be (2, N) logits (background, object)");
    if (n && s.dims[1] != n)
      expectDims(s, {2, n}, src("objectness_score"),
                 "point_clouds' " + std::to_string(n) + " points");
    n = s.dims[1];
    b.objectnessLogits = s.values;
    b.objectness.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double bg = s.values[i], obj = s.values[n + i];
      b.objectness[i] =
          static_cast<float>(1.0 / (1.0 + std::exp(bg - obj)));  // softmax of two logits
    }
  }
  if (z.has("graspness_score")) {
    Sample s = sampleOf(z, "graspness_score", 1, batch);
    if (s.dims.size() == 1 && n && s.dims[0] != n)
      expectDims(s, {n}, src("graspness_score"), std::to_string(n) + " points");
    b.graspness = std::move(s.values);
  }
  if (z.has("xyz_graspable")) {
    const Sample s = sampleOf(z, "xyz_graspable", 2, batch);
    if (s.dims.size() != 2 || s.dims[1] != 3)
      throw Error(src("xyz_graspable"), "must be (M, 3) seed points");
    b.seeds = toPoints(s.values);
    m = b.seeds.size();
  }
  const auto perSeed = [&](const char* key, std::vector<std::size_t> tail,
                           std::vector<float>& out) {
    if (!z.has(key)) return;
    Sample s = sampleOf(z, key, tail.size() + 1, batch);
    if (!m) m = s.dims[0];
    std::vector<std::size_t> want = {m};
    want.insert(want.end(), tail.begin(), tail.end());
    expectDims(s, want, src(key), "xyz_graspable's " + std::to_string(m) + " seeds");
    out = std::move(s.values);
  };
  perSeed("view_score", {300}, b.viewScores);
  perSeed("grasp_score_pred", {12, 4}, b.graspScores);
  perSeed("grasp_width_pred", {12, 4}, b.graspWidths);
  for (auto& w : b.graspWidths)
    w /= 10.f;  // GSNet regresses 10 × width
  std::vector<float> top;
  perSeed("grasp_top_view_inds", {}, top);
  for (float v : top) {
    if (v < 0 || v >= 300 || v != std::floor(v))
      throw Error(src("grasp_top_view_inds"), "holds a view index outside 0..299");
    b.topViews.push_back(static_cast<int>(v));
  }
  if (z.has("grasps")) {
    const NpyArray g = z.read("grasps");
    if (g.shape.size() != 2 || g.shape[1] != 17)
      throw Error(src("grasps"), "is " + g.describe() + "; a GraspGroup is (K, 17)");
    b.grasps = graspsFromRows(g.toDouble(), g.shape[0], src("grasps"));
  }
  if (b.points.empty() && b.seeds.empty() && b.grasps.empty())
    throw Error(path, "holds none of GSNet's keys (point_clouds, xyz_graspable, grasps, ...)");
  return b;
}

std::vector<BundleArray> bundleArrays(const PredictionBundle& b, bool forwardPass) {
  std::vector<BundleArray> out;
  const std::size_t n = b.points.size(), m = b.seeds.size();
  const auto points = [](const std::vector<Eigen::Vector3f>& p) {
    std::vector<float> v;
    v.reserve(3 * p.size());
    for (const auto& x : p)
      v.insert(v.end(), {x.x(), x.y(), x.z()});
    return v;
  };
  if (n) out.push_back({"point_clouds", {1, n, 3}, points(b.points), {}});
  if (b.objectnessLogits.size() == 2 * n && n) {
    out.push_back({"objectness_score", {1, 2, n}, b.objectnessLogits, {}});
  } else if (b.objectness.size() == n && n) {
    // Only probabilities (a bundle built in memory): logits that give them back, (0, logit p).
    std::vector<float> logits(2 * n, 0.f);
    for (std::size_t i = 0; i < n; ++i) {
      const double p = std::clamp<double>(b.objectness[i], 1e-7, 1 - 1e-7);
      logits[n + i] = static_cast<float>(std::log(p / (1 - p)));
    }
    out.push_back({"objectness_score", {1, 2, n}, std::move(logits), {}});
  }
  if (b.graspness.size() == n && n) out.push_back({"graspness_score", {1, n}, b.graspness, {}});
  const bool seeds = m || forwardPass;
  if (seeds) out.push_back({"xyz_graspable", {1, m, 3}, points(b.seeds), {}});
  if (b.viewScores.size() == m * 300 && seeds)
    out.push_back({"view_score", {1, m, 300}, b.viewScores, {}});
  if (b.topViews.size() == m && seeds) {
    std::vector<float> top;
    for (int v : b.topViews)
      top.push_back(static_cast<float>(v));
    out.push_back({"grasp_top_view_inds", {1, m}, std::move(top), {}});
  }
  if (b.graspScores.size() == m * 48 && seeds)
    out.push_back({"grasp_score_pred", {1, m, 12, 4}, b.graspScores, {}});
  if (b.graspWidths.size() == m * 48 && seeds) {
    std::vector<float> widths10;
    for (float w : b.graspWidths)
      widths10.push_back(10.f * w);
    out.push_back({"grasp_width_pred", {1, m, 12, 4}, std::move(widths10), {}});
  }
  if (!b.grasps.empty() || forwardPass)
    out.push_back({"grasps", {b.grasps.size(), 17}, {}, graspRows(b.grasps)});
  return out;
}

void writePredictionBundle(const std::string& path, const PredictionBundle& b, bool forwardPass) {
  const std::vector<BundleArray> arrays = bundleArrays(b, forwardPass);
  std::vector<NpzMember> members;
  for (const BundleArray& a : arrays)
    members.push_back({a.key, a.f64.empty() ? DType::Float32 : DType::Float64, a.shape,
                       a.f64.empty() ? static_cast<const void*>(a.f32.data()) : a.f64.data()});
  writeNpz(path, members, true);
}

}  // namespace graspscope::io
