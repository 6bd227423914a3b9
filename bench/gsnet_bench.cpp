// graspscope: bench/gsnet_bench.cpp — GSNet inference time per stage and peak memory, at the
// paper's width (C = 512, random weights: the time does not depend on them) and for the shipped
// small model, on 15,000 points sampled from a real frame (or the default synthetic frame).
//
//   build/bin/bench_gsnet [MODEL.pt]
//
// With ../shared's GSNet reference fixture it first times the published checkpoint on the
// fixture's 15,000 points (no sampling).
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <torch/torch.h>

#include "bench/bench_args.h"
#include "bench/bench_timer.h"
#include "engine/core/log.h"
#include "engine/gsnet/net/gsnet_inference.h"
#include "io/dataset/input.h"

namespace fs = std::filesystem;
using namespace graspscope;

namespace {

double peakRssMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

void timeModel(const std::string& title, gsnet::GsnetNet& net,
               const std::vector<Eigen::Vector3f>& cloud, bool uniform, bool asSampled = false) {
  net->eval();
  gsnet::InferenceOptions o;
  o.uniformSeeds = uniform;
  o.asSampled = asSampled;
  std::vector<gsnet::GsnetOutput> runs;
  const auto total = bench::timeRepeated(6, [&] {
    runs.emplace_back();
    gsnet::predictGsnet(net, cloud, o, runs.back());
  });
  runs.erase(runs.begin());  // the first run pays one-off allocations
  std::vector<double> t(total.begin() + 1, total.end());
  bench::printHeader(title);
  const auto stage = [&](double gsnet::GsnetOutput::*m) {
    std::vector<double> v;
    for (const auto& r : runs)
      v.push_back(r.*m);
    return v;
  };
  bench::printRow("sampling + voxels", stage(&gsnet::GsnetOutput::msSample));
  bench::printRow("backbone + graspable head", stage(&gsnet::GsnetOutput::msBackbone));
  bench::printRow("graspable FPS", stage(&gsnet::GsnetOutput::msFps));
  bench::printRow("view head", stage(&gsnet::GsnetOutput::msView));
  bench::printRow("cylinder grouping", stage(&gsnet::GsnetOutput::msGroup));
  bench::printRow("operation head (CloudCrop + SWAD)", stage(&gsnet::GsnetOutput::msOperation));
  bench::printRow("decode", stage(&gsnet::GsnetOutput::msDecode));
  bench::printRow("total", t);
  std::printf("%zu graspable, %zu seeds; peak RSS so far %.0f MiB\n", runs.back().graspableCount,
              runs.back().seeds.size(), peakRssMiB());
}

}  // namespace

int main(int argc, char** argv) {
  bench::checkBenchArgs(
      argc, argv,
      "Times GSNet inference per stage: the published checkpoint, paper width, the shipped model.",
      {{"MODEL", bench::BenchArg::Kind::Path,
        "graspscope model or checkpoint (default assets/models/gsnet_small.pt)"}});
  // libgomp reads its wait policy when it loads: set it (as the app does before dlopen) and
  // start again.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    setenv("OPENBLAS_NUM_THREADS", "1", 1);
    execv("/proc/self/exe", argv);
  }
  Log::setLevel(LogLevel::Quiet);
  gsnet::initGsnetRuntime();  // the plugin's settings: 2 torch threads, 1 OpenBLAS thread, malloc
  const fs::path real = fs::path(GRASPSCOPE_SHARED_DIR) / "data/graspnet-baseline";
  io::InputOptions in;
  const std::string source = fs::exists(real) ? real.string() : "out/default-dataset";
  const io::LoadedInput input = io::loadInput(source, in);
  std::printf("cloud %s: %zu points (15000 sampled), torch threads %d, OMP_WAIT_POLICY %s\n",
              source.c_str(), input.cloud.size(), at::get_num_threads(),
              std::getenv("OMP_WAIT_POLICY"));
  // The published checkpoint on the points it was run on (paper width, 13,475 graspable
  // points, 1024 seeds): the reference fixture, when ../shared has it.
  const fs::path ref = fs::path(GRASPSCOPE_SHARED_DIR) / "data/fixtures/gsnet_reference";
  if (fs::exists(ref / "gsnet_reference.tar")) {
    const io::LoadedInput pts = io::loadInput((ref / "input_points.npy").string(), in);
    gsnet::GsnetNet published = gsnet::loadGsnet((ref / "gsnet_reference.tar").string());
    timeModel("paper width, graspness_implementation checkpoint, fixture's 15000 points", published,
              pts.cloud.positions, false, true);
  }
  {
    torch::manual_seed(0);
    gsnet::GsnetNet paper(gsnet::GsnetConfig::paper());
    // Random weights predict (almost) nothing graspable; FPS over all points gives the heads
    // their full 1024 seeds, so every stage is timed at its real size.
    timeModel("paper width (C = 512), random weights, FPS over all points", paper,
              input.cloud.positions, true);
  }
  const std::string model =
      argc > 1 ? argv[1]
               : (fs::path(GRASPSCOPE_SOURCE_DIR) / "assets/models/gsnet_small.pt").string();
  if (fs::exists(model)) {
    gsnet::GsnetNet small = gsnet::loadGsnet(model);
    timeModel("shipped small model (" + model + ")", small, input.cloud.positions, false);
  }
  return 0;
}
