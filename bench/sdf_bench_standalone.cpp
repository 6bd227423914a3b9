// graspscope: bench/sdf_bench_standalone.cpp — buildSdf (models/NNN/textured.sdf) on the
// synthetic object library, one model per shape kind, plus writing and reading the text file.
//
// usage: bench_sdf [DIM] [SEED]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "bench/bench_args.h"
#include "engine/core/parallel.h"
#include "engine/geometry/sdf_builder.h"
#include "engine/synth/object_library.h"
#include "io/formats/sdf_file.h"

using namespace graspscope;

namespace {
double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  bench::checkBenchArgs(
      argc, argv, "Times building a model SDF (graspscope sdf).",
      {{"DIM", bench::BenchArg::Kind::Count, "samples on the longest axis (default 100)"},
       {"SEED", bench::BenchArg::Kind::Text, "object library seed (default 1)"}});
  SdfBuildOptions options;
  options.dim = argc > 1 ? std::atoi(argv[1]) : 100;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const auto library = makeObjectLibrary(kShapeKindCount, seed);
  const std::string path =
      (std::filesystem::temp_directory_path() / "graspscope_bench_sdf.sdf").string();
  std::printf("buildSdf, dim %d, padding %d, %u threads\n\n", options.dim, options.padding,
              workerCount());
  std::printf("| model | triangles | grid | cells | build s | write s | read s | MB |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  double total = 0, worst = 0;
  for (const auto& m : library) {
    auto t0 = std::chrono::steady_clock::now();
    const SdfGrid g = buildSdf(m.mesh, options);
    const double build = seconds(t0);
    t0 = std::chrono::steady_clock::now();
    io::writeSdf(path, g);
    const double write = seconds(t0);
    t0 = std::chrono::steady_clock::now();
    const SdfGrid back = io::readSdf(path);
    const double read = seconds(t0);
    const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
    std::printf("| %s | %zu | %dx%dx%d | %.2fM | %.2f | %.2f | %.2f | %.1f |\n", m.name.c_str(),
                m.mesh.size(), g.dims.x(), g.dims.y(), g.dims.z(),
                static_cast<double>(g.size()) / 1e6, build, write, read, mb);
    if (back.values != g.values) std::printf("  round trip differs!\n");
    total += build;
    worst = std::max(worst, build);
  }
  std::filesystem::remove(path);
  std::printf("\nbuild: mean %.2f s per model, worst %.2f s\n", total / library.size(), worst);
  return 0;
}
