// graspscope: engine/gsnet/net/gsnet_inference.cpp — GSNet's forward pass from a cloud to grasps.
#include "engine/gsnet/net/gsnet_inference.h"

#include <dlfcn.h>
#include <malloc.h>
#include <pthread.h>
#include <torch/torch.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "engine/core/error.h"
#include "engine/core/parallel.h"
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

std::atomic<bool> forkedChild{false};

// dlsym, so that the library does not depend on OpenBLAS being the BLAS.
void setBlasThreads(int n) {
  using SetThreads = void (*)(int);
  if (auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set(n);
}

int blasThreads() {
  using GetThreads = int (*)();
  auto* get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  return get ? get() : 0;
}

}  // namespace

unsigned gsnetThreads(unsigned threads) {
  if (forkedChild.load()) return 1;
  if (threads > 0) return threads;
  if (const char* n = std::getenv("GRASPSCOPE_TORCH_THREADS"))
    return static_cast<unsigned>(std::max(1, std::atoi(n)));
  return availableCpus();
}

TorchThreadScope::TorchThreadScope(unsigned threads)
    : torch_(at::get_num_threads()), blas_(blasThreads()) {
  initGsnetRuntime();  // after the caller's counts are saved: its first call sets them
  at::set_num_threads(static_cast<int>(gsnetThreads(threads)));
  setBlasThreads(1);
}

TorchThreadScope::~TorchThreadScope() {
  at::set_num_threads(std::max(1, torch_));
  if (blas_ > 0) setBlasThreads(blas_);
}

void initGsnetRuntime() {
  static std::once_flag once;
  std::call_once(once, [] {
    // A child of fork() keeps this flag set: its entry points run on one thread.
    pthread_atfork(nullptr, nullptr, [] { forkedChild.store(true); });
    at::set_num_threads(static_cast<int>(gsnetThreads(0)));
    setBlasThreads(1);
    const char* tunables = std::getenv("GLIBC_TUNABLES");  // the app sets malloc.hugetlb
    if (!std::getenv("MALLOC_MMAP_THRESHOLD_") &&
        !(tunables && std::strstr(tunables, "mmap_threshold"))) {
      mallopt(M_MMAP_THRESHOLD, 32 << 20);
      mallopt(M_TRIM_THRESHOLD, 256 << 20);
    }
  });
}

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
    out.mask = graspableMask(obj0, obj1, graspness);
    for (std::uint8_t v : out.mask)
      out.graspable += v;
    out.picks = furthestPointSample(cloud, kNumSeeds);
    out.indices = out.picks;
    return out;
  }
  SeedSelection s = selectSeeds(cloud, obj0, obj1, graspness, kNumSeeds);
  out.graspable = s.graspable.size();
  out.indices = std::move(s.seeds);
  out.picks = std::move(s.picks);
  out.mask = graspableMask(obj0, obj1, graspness);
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

void forwardGsnet(GsnetNet& net, std::span<const Eigen::Vector3f> cloud, bool uniformSeeds,
                  GsnetEndPoints& out) {
  out = GsnetEndPoints{};
  if (cloud.empty()) throw std::invalid_argument("gsnet: the network needs at least one point");
  torch::NoGradGuard noGrad;
  net->eval();
  auto t = Clock::now();

  // §6.2: float32 points / 0.005 floored, unique voxels; features all ones.
  const torch::Tensor points = pointsTensor({cloud});
  out.voxels = sparseQuantize(points, kVoxelSize);
  const SparseTensor input = makeSparseTensor(out.voxels.coords, out.voxels.feats);
  out.msVoxels = msSince(t);

  const auto n = static_cast<std::int64_t>(cloud.size());
  const PointFeatures pf = net->encode(input, out.voxels.quantize2original, 1, n, false);
  out.voxelFeatures = pf.voxelFeatures;
  out.objectness = pf.objectness;
  out.graspness = pf.graspness;
  const std::vector<float> logits = toFloatVector(pf.objectness);  // (1,2,N)
  const std::vector<float> graspness = toFloatVector(pf.graspness);
  out.msBackbone = msSince(t);

  const std::span<const float> obj0(logits.data(), n), obj1(logits.data() + n, n);
  ChosenSeeds chosen = chooseSeeds(cloud, obj0, obj1, graspness, uniformSeeds);
  out.graspableMask = std::move(chosen.mask);
  out.graspableCount = chosen.graspable;
  out.fpsIndices = std::move(chosen.picks);
  out.seedIndices = std::move(chosen.indices);
  out.msFps = msSince(t);
  if (out.seedIndices.empty()) return;  // the reference's forward fails here
  const auto m = static_cast<std::int64_t>(out.seedIndices.size());
  std::vector<Eigen::Vector3f> seeds;
  seeds.reserve(out.seedIndices.size());
  for (int i : out.seedIndices)
    seeds.push_back(cloud[static_cast<std::size_t>(i)]);
  const torch::Tensor seedIndex = indexTensor({out.seedIndices}, {1, m});
  out.seedXyz = points.gather(1, seedIndex.unsqueeze(2).expand({1, m, 3}));
  // The seeds' rows of the voxel features: the per-point (1, C, N) tensor is never built.
  const torch::Tensor seedVoxels = out.voxels.quantize2original.index_select(0, seedIndex[0]);
  out.seedFeatures = pf.voxelFeatures.index_select(0, seedVoxels).t().contiguous().unsqueeze(0);

  const ApproachOutput view = net->approach(out.seedFeatures);
  out.viewScore = view.viewScore;
  out.resFeatures = view.resFeatures;
  const torch::Tensor topViews = view.topViewInds.to(torch::kInt).contiguous();
  out.topViews.assign(topViews.data_ptr<int>(), topViews.data_ptr<int>() + m);
  out.topViewXyz = topViewXyz(out.topViews);
  out.topViewRot = topViewRotations(out.topViews);
  out.msView = msSince(t);

  const CylinderParams cylinder;
  out.cylinderIdx = cylinderQuery(seeds, seeds, out.topViewRot, cylinder);
  const torch::Tensor groups = indexTensor({out.cylinderIdx}, {1, m, cylinder.nsample});
  out.msGroup = msSince(t);

  const torch::Tensor rotations = rotationsTensor({out.topViewRot});
  out.cropFeatures = net->crop->forward(out.seedXyz, view.seedFeatures, groups, rotations);
  const SwadOutput swad = net->swad->forward(out.cropFeatures);
  out.graspScore = swad.score;
  out.graspWidth = swad.width;
  out.msOperation = msSince(t);

  out.grasps =
      decodeGrasps(seeds, out.topViewXyz, toFloatVector(swad.score), toFloatVector(swad.width));
  out.msDecode = msSince(t);
}

void predictGsnet(GsnetNet& net, const std::vector<Eigen::Vector3f>& cloud,
                  const InferenceOptions& options, GsnetOutput& out) {
  out = GsnetOutput{};
  auto t = Clock::now();
  // §6.2: sampling (with replacement only when the cloud is short), unless the cloud already
  // is the network's input.
  if (options.asSampled) {
    if (cloud.empty()) throw Error("GSNet: the input has no points");
    out.points = cloud;
  } else {
    out.points =
        gatherPoints(cloud, samplePointIndices(cloud.size(), options.points, options.seed));
  }
  const double msSampling = msSince(t);

  GsnetEndPoints ep;
  forwardGsnet(net, out.points, options.uniformSeeds, ep);
  out.objectness = toFloatVector(torch::softmax(ep.objectness, 1).select(1, 1));
  out.objectnessLogits = toFloatVector(ep.objectness);  // (1, 2, N): the end_points' values
  out.graspness = toFloatVector(ep.graspness);
  out.graspableCount = ep.graspableCount;
  out.msSample = msSampling + ep.msVoxels;
  out.msBackbone = ep.msBackbone;
  out.msFps = ep.msFps;
  if (ep.seedIndices.empty()) return;  // we report the points and heads, no seeds or grasps
  for (int i : ep.seedIndices)
    out.seeds.push_back(out.points[static_cast<std::size_t>(i)]);
  out.viewScores = toFloatVector(ep.viewScore);
  out.topViews = ep.topViews;
  out.graspScores = toFloatVector(ep.graspScore);
  out.graspWidths = toFloatVector(ep.graspWidth);
  for (float& w : out.graspWidths)
    w /= 10.0f;
  out.grasps = std::move(ep.grasps);
  out.msView = ep.msView;
  out.msGroup = ep.msGroup;
  out.msOperation = ep.msOperation;
  out.msDecode = ep.msDecode;
}

}  // namespace graspscope::gsnet
