// graspscope: bench/ap_decomposition_bench_standalone.cpp — what the AP decomposition adds to
// the evaluation of a frame (issue 27: ≤ 5 % of eval). A frame as evaluateFrame leaves it at
// GraspNet's sizes (1,024 input grasps, the top 50 ranked over 10 objects with mixed outcomes)
// is decomposed and its shares written to JSON, as frameScore and the results writer do.
//
//   build/bin/bench_ap_decomposition [ITERATIONS]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "engine/eval/ap_decomposition.h"
#include "io/dataset/eval_json.h"

using namespace graspscope;

int main(int argc, char** argv) {
  const int iterations = argc > 1 ? std::atoi(argv[1]) : 20000;
  std::mt19937 rng(5);
  FrameEvaluation e;
  e.verdicts.resize(1024);
  std::vector<std::size_t> order(1024);
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  const EvalOutcome outcomes[] = {EvalOutcome::Success, EvalOutcome::Collision, EvalOutcome::Empty,
                                  EvalOutcome::NoContact, EvalOutcome::NoForceClosure};
  for (int r = 0; r < 50; ++r) {
    GraspEvalVerdict& v = e.verdicts[order[static_cast<std::size_t>(r)]];
    v.stage = EvalStage::Evaluated;
    v.rank = r;
    v.outcome = outcomes[rng() % 5];
    v.score = v.outcome == EvalOutcome::Success ? 0.2 * double(1 + rng() % 6) : -1;
    v.modelId = static_cast<int>(rng() % 10);
  }
  e.accuracy.assign(50, {});
  for (std::size_t j = 0; j < 6; ++j) {
    int good = 0;
    for (std::size_t k = 0; k < 50; ++k) {
      for (const auto& v : e.verdicts)
        if (v.rank == static_cast<int>(k) && succeedsAt(v.score, j)) ++good;
      e.accuracy[k][j] = good / double(k + 1);
    }
  }
  std::vector<double> us;
  double sink = 0;
  for (int round = 0; round < 11; ++round) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < iterations / 11 + 1; ++i) {
      const FrameApShares s = decomposeFrameAp(e);
      const auto j = io::apShareJson(s.frame);
      const auto o = io::objectSharesJson(s.objects);
      sink += s.frame.earned[0] + static_cast<double>(j.size() + o.size());
    }
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() /
                 double(iterations / 11 + 1));
  }
  std::sort(us.begin(), us.end());
  std::printf(
      "decomposeFrameAp + its JSON, 1,024 grasps, 50 ranked, 10 objects: median %.2f us "
      "per frame (min %.2f; %d iterations in 11 rounds) [%g]\n",
      us[5], us[0], iterations, sink > 0 ? 1.0 : 0.0);
}
