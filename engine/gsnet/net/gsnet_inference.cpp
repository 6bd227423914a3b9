// graspscope: engine/gsnet/net/gsnet_inference.cpp — GSNet's forward pass from a cloud to grasps.
#include "engine/gsnet/net/gsnet_inference.h"

#include <torch/torch.h>

#include <chrono>
#include <stdexcept>

#include "engine/gsnet/approach_views.h"
#include "engine/gsnet/cylinder_query.h"
#include "engine/gsnet/grasp_decode.h"
#include "engine/gsnet/input_pipeline.h"
#include "engine/gsnet/seed_selection.h"

namespace graspscope::gsnet {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point& t) {
  const auto now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

}  // namespace

std::vector<float> toFloatVector(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kCPU, torch::kFloat).contiguous();
  const float* p = c.data_ptr<float>();
  return std::vector<float>(p, p + c.numel());
}

torch::Tensor pointsTensor(const std::vector<std::span<const Eigen::Vector3f>>& clouds) {
  if (clouds.empty() || clouds[0].empty())
    throw std::invalid_argument("gsnet: a batch needs at least one non-empty cloud");
  const auto n = static_cast<std::int64_t>(clouds[0].size());
  torch::Tensor t = torch::empty({static_cast<std::int64_t>(clouds.size()), n, 3});
  float* p = t.data_ptr<float>();
  for (const auto& cloud : clouds) {
    if (static_cast<std::int64_t>(cloud.size()) != n)
      throw std::invalid_argument("gsnet: clouds of one batch must have equal sizes (" +
                                  std::to_string(cloud.size()) + " vs " + std::to_string(n) + ")");
    for (const Eigen::Vector3f& q : cloud) {
      *p++ = q.x();
      *p++ = q.y();
      *p++ = q.z();
    }
  }
  return t;
}

torch::Tensor rotationsTensor(const std::vector<std::vector<Eigen::Matrix3f>>& rotations) {
  const auto b = static_cast<std::int64_t>(rotations.size());
  const auto m = b > 0 ? static_cast<std::int64_t>(rotations[0].size()) : 0;
  torch::Tensor t = torch::empty({b, m, 3, 3});
  float* p = t.data_ptr<float>();
  for (const auto& sample : rotations) {
    if (static_cast<std::int64_t>(sample.size()) != m)
      throw std::invalid_argument("gsnet: every sample needs the same number of rotations");
    for (const Eigen::Matrix3f& r : sample)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          *p++ = r(i, j);
  }
  return t;
}

torch::Tensor indexTensor(const std::vector<std::vector<int>>& indices,
                          std::vector<std::int64_t> shape) {
  std::vector<std::int64_t> flat;
  for (const auto& sample : indices)
    flat.insert(flat.end(), sample.begin(), sample.end());
  return torch::tensor(flat, torch::kLong).reshape(shape);
}

ChosenSeeds chooseSeeds(std::span<const Eigen::Vector3f> cloud, std::span<const float> obj0,
                        std::span<const float> obj1, std::span<const float> graspness,
                        bool uniform) {
  ChosenSeeds out;
  if (uniform) {
    const std::vector<std::uint8_t> mask = graspableMask(obj0, obj1, graspness);
    for (std::uint8_t v : mask)
      out.graspable += v;
    out.indices = furthestPointSample(cloud, kNumSeeds);
    return out;
  }
  SeedSelection s = selectSeeds(cloud, obj0, obj1, graspness, kNumSeeds);
  out.graspable = s.graspable.size();
  out.indices = std::move(s.seeds);
  return out;
}

std::pair<torch::Tensor, torch::Tensor> gatherSeeds(const torch::Tensor& points,
                                                    const torch::Tensor& features,
                                                    const torch::Tensor& seedIndex) {
  const auto b = seedIndex.size(0), m = seedIndex.size(1), c = features.size(1);
  torch::Tensor xyz = points.gather(1, seedIndex.unsqueeze(2).expand({b, m, 3}));
  torch::Tensor feat = features.gather(2, seedIndex.unsqueeze(1).expand({b, c, m}));
  return {xyz, feat};
}

torch::Tensor groupSeeds(const std::vector<std::vector<Eigen::Vector3f>>& seeds,
                         const std::vector<std::vector<Eigen::Matrix3f>>& rotations) {
  std::vector<std::vector<int>> groups;
  groups.reserve(seeds.size());
  for (std::size_t b = 0; b < seeds.size(); ++b)
    groups.push_back(cylinderQuery(seeds[b], seeds[b], rotations[b]));
  const CylinderParams params;
  const auto m = seeds.empty() ? 0 : static_cast<std::int64_t>(seeds[0].size());
  return indexTensor(groups, {static_cast<std::int64_t>(seeds.size()), m, params.nsample});
}

void predictGsnet(GsnetNet& net, const std::vector<Eigen::Vector3f>& cloud,
                  const InferenceOptions& options, GsnetOutput& out) {
  out = GsnetOutput{};
  torch::NoGradGuard noGrad;
  net->eval();
  auto t = Clock::now();

  // §6.2: sampling (with replacement only when the cloud is short) and voxels.
  const std::vector<int> picked = samplePointIndices(cloud.size(), options.points, options.seed);
  out.points = gatherPoints(cloud, picked);
  const torch::Tensor points = pointsTensor({std::span<const Eigen::Vector3f>(out.points)});
  const QuantizedCloud q = sparseQuantize(points, kVoxelSize);
  const SparseTensor input = makeSparseTensor(q.coords, q.feats);
  out.msSample = msSince(t);

  const auto n = static_cast<std::int64_t>(out.points.size());
  const PointFeatures pf = net->encode(input, q.quantize2original, 1, n);
  const std::vector<float> logits = toFloatVector(pf.objectness);  // (1,2,N)
  out.objectness = toFloatVector(torch::softmax(pf.objectness, 1).select(1, 1));
  out.graspness = toFloatVector(pf.graspness);
  out.msBackbone = msSince(t);

  const std::span<const float> obj0(logits.data(), n), obj1(logits.data() + n, n);
  ChosenSeeds chosen = chooseSeeds(out.points, obj0, obj1, out.graspness, options.uniformSeeds);
  out.graspableCount = chosen.graspable;
  out.msFps = msSince(t);
  if (chosen.indices.empty()) return;  // the reference's forward fails here; we report nothing
  const auto m = static_cast<std::int64_t>(chosen.indices.size());
  for (int i : chosen.indices)
    out.seeds.push_back(out.points[static_cast<std::size_t>(i)]);
  const torch::Tensor seedIndex = indexTensor({chosen.indices}, {1, m});
  auto [seedXyz, seedFeat] = gatherSeeds(points, pf.features, seedIndex);

  const ApproachOutput view = net->approach(seedFeat);
  out.viewScores = toFloatVector(view.viewScore);
  const torch::Tensor topViews = view.topViewInds.to(torch::kInt).contiguous();
  out.topViews.assign(topViews.data_ptr<int>(), topViews.data_ptr<int>() + m);
  std::vector<std::vector<Eigen::Matrix3f>> rotations{topViewRotations(out.topViews)};
  out.msView = msSince(t);

  const torch::Tensor groups = groupSeeds({out.seeds}, rotations);
  out.msGroup = msSince(t);

  const SwadOutput swad =
      net->grasp(seedXyz, view.seedFeatures, groups, rotationsTensor(rotations));
  out.graspScores = toFloatVector(swad.score);
  const std::vector<float> rawWidths = toFloatVector(swad.width);
  out.graspWidths.resize(rawWidths.size());
  for (std::size_t i = 0; i < rawWidths.size(); ++i)
    out.graspWidths[i] = rawWidths[i] / 10.0f;
  out.msOperation = msSince(t);

  out.grasps = decodeGrasps(out.seeds, topViewXyz(out.topViews), out.graspScores, rawWidths);
  out.msDecode = msSince(t);
}

}  // namespace graspscope::gsnet
