// graspscope: bench/compare_inputs_bench_standalone.cpp — the inputs of the `compare` benchmark
// (issue 27: two full-benchmark results, 90 scenes × 256 frames, ≤ 60 s and ≤ 2 GB): two eval
// runs written as `graspscope eval -o` writes them (NAME.json, NAME_verdicts/) with their dumps,
// built from random frames instead of evaluations. Each frame has GRASPS rows around 10 objects,
// the first 50 ranked with mixed outcomes; run B is run A with every grasp moved ~5 mm and turned
// ~5°, some outcomes changed and the ranking shuffled, so most grasps match and some change.
//
//   build/bin/bench_compare_inputs OUT_DIR [SCENES=90] [FRAMES=256] [GRASPS=128]
// then: graspscope compare OUT_DIR/a.json OUT_DIR/b.json --json OUT_DIR/c.json
// (bench/compare_bench.sh)
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "engine/eval/ap_decomposition.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/eval_results.h"
#include "io/dataset/eval_run.h"
#include "io/formats/grasp_files.h"

using namespace graspscope;
namespace fs = std::filesystem;

namespace {

const EvalOutcome kOutcomes[] = {EvalOutcome::Success,   EvalOutcome::Success,
                                 EvalOutcome::Collision, EvalOutcome::Empty,
                                 EvalOutcome::NoContact, EvalOutcome::NoForceClosure};

struct FrameFiles {
  GraspGroup grasps;
  FrameEvaluation e;
};

// A frame of run A, or (with `base`) run B made from A's.
FrameFiles makeFrame(std::mt19937_64& rng, std::size_t n, const FrameFiles* base) {
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> jitter(0, 0.005 / std::sqrt(3.0));
  FrameFiles f;
  f.grasps.resize(n);
  f.e.verdicts.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Grasp& g = f.grasps[i];
    if (base) {
      g = base->grasps[i];
      g.translation += Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
      g.rotation =
          Eigen::AngleAxisd(0.087 * u(rng), Eigen::Vector3d::Random().normalized()) * g.rotation;
    } else {
      const int object = static_cast<int>(i % 10);
      g.translation = Eigen::Vector3d(0.1 * (object % 5) - 0.2, 0.1 * (object / 5), 0.6) +
                      Eigen::Vector3d(0.04 * u(rng), 0.04 * u(rng), 0.04 * u(rng));
      g.rotation = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
      g.width = 0.02 + 0.08 * u(rng);
      g.objectId = object;
    }
    g.score = u(rng);
    GraspEvalVerdict& v = f.e.verdicts[i];
    v.stage = EvalStage::RemovedByNms;
    v.outcome = EvalOutcome::NotEvaluated;
    v.modelId = static_cast<int>(i % 10);
  }
  // The first 50 rows (A's) hold the ranked positions, in a shuffled order.
  std::vector<int> ranks(std::min<std::size_t>(50, n));
  for (std::size_t r = 0; r < ranks.size(); ++r)
    ranks[r] = static_cast<int>(r);
  std::shuffle(ranks.begin(), ranks.end(), rng);
  for (std::size_t i = 0; i < ranks.size(); ++i) {
    GraspEvalVerdict& v = f.e.verdicts[i];
    v.stage = EvalStage::Evaluated;
    v.rank = ranks[i];
    v.object = v.modelId;
    const bool keep = base && u(rng) < 0.8;
    v.outcome = keep ? base->e.verdicts[i].outcome : kOutcomes[rng() % 6];
    v.score = v.outcome == EvalOutcome::Success ? 0.2 * double(1 + rng() % 6) : -1;
  }
  f.e.accuracy.assign(50, {});
  for (std::size_t j = 0; j < 6; ++j) {
    int good = 0;
    std::vector<const GraspEvalVerdict*> byRank(50, nullptr);
    for (const auto& v : f.e.verdicts)
      if (v.rank >= 0) byRank[static_cast<std::size_t>(v.rank)] = &v;
    for (std::size_t k = 0; k < 50; ++k) {
      good += byRank[k] && succeedsAt(byRank[k]->score, j) ? 1 : 0;
      f.e.accuracy[k][j] = good / double(k + 1);
    }
  }
  summariseAccuracy(f.e.accuracy, f.e.ap, f.e.ap08, f.e.ap04);
  f.e.input = n;
  f.e.afterNms = f.e.afterCap = f.e.evaluated = ranks.size();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage = "usage: %s OUT_DIR [SCENES=90] [FRAMES=256] [GRASPS=128]\n";
  if (argc >= 2 && std::string(argv[1]) == "--help") {
    std::printf(usage, argv[0]);
    return 0;
  }
  const int scenes = argc > 2 ? std::atoi(argv[2]) : 90;
  const int frames = argc > 3 ? std::atoi(argv[3]) : 256;
  const long graspsArg = argc > 4 ? std::atol(argv[4]) : 128;
  std::error_code ec;
  if (argc < 2 || argc > 5 || scenes < 1 || scenes > 1000 || frames < 1 || frames > 256 ||
      graspsArg < 0 || graspsArg > 4096 ||
      (fs::exists(argv[1], ec) && !fs::is_directory(argv[1], ec))) {
    std::fprintf(stderr, usage, argv[0]);
    return 1;
  }
  const fs::path out = argv[1];
  const std::size_t grasps = static_cast<std::size_t>(graspsArg);
  std::mt19937_64 rng(27);
  io::EvalRun runs[2];
  for (int k = 0; k < 2; ++k) {
    runs[k].dataset = (out / "dataset").string();
    runs[k].dump = (out / (k ? "dump_b" : "dump_a")).string();
    runs[k].camera = "kinect";
  }
  for (int s = 0; s < scenes; ++s) {
    io::SceneScore sc[2];
    for (int f = 0; f < frames; ++f) {
      const FrameFiles a = makeFrame(rng, grasps, nullptr);
      const FrameFiles b = makeFrame(rng, grasps, &a);
      for (int k = 0; k < 2; ++k) {
        const FrameFiles& x = k ? b : a;
        sc[k].frames.push_back(io::frameScore(f, x.e));
        if (grasps == 0) continue;
        const std::string dump = io::dumpPath(runs[k].dump, 100 + s, "kinect", f);
        fs::create_directories(fs::path(dump).parent_path());
        io::writeGraspGroup(dump, x.grasps);
        const std::string v = io::verdictPath((out / (k ? "b_verdicts" : "a_verdicts")).string(),
                                              100 + s, "kinect", f);
        fs::create_directories(fs::path(v).parent_path());
        io::writeVerdicts(v, x.e.verdicts);
      }
    }
    for (int k = 0; k < 2; ++k) {
      sc[k].scene = 100 + s;
      runs[k].scenes.push_back(std::move(sc[k]));
    }
    std::fprintf(stderr, "\rscene %d/%d", s + 1, scenes);
  }
  std::fprintf(stderr, "\n");
  for (int k = 0; k < 2; ++k) {
    io::SplitScore seen;
    seen.name = "seen";
    for (const auto& s : runs[k].scenes)
      seen.scenes.push_back(s.scene);
    io::summariseRun(runs[k], {seen});
    io::writeEvalResults((out / (k ? "b.json" : "a.json")).string(), runs[k]);
  }
  std::printf("wrote %s/a.json and b.json: %d scenes x %d frames, %zu grasps per frame\n",
              out.string().c_str(), scenes, frames, grasps);
}
