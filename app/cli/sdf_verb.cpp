// graspscope: app/cli/sdf_verb.cpp — `graspscope sdf MESH.obj -o textured.sdf`: the signed distance
// grid that graspnetAPI's evaluator (dex-net) reads for its contacts, from a closed mesh.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/progress.h"
#include "engine/geometry/sdf_builder.h"
#include "io/formats/mesh_files.h"
#include "io/formats/sdf_file.h"

namespace graspscope::app {
namespace {
namespace fs = std::filesystem;

struct SdfFlags {
  std::string mesh, output;
  SdfBuildOptions build;
};

// Refuses outputs that the atomic write (temporary file + rename) would wreck or that cannot
// hold a file: the input mesh itself, a folder, a device such as /dev/null (renaming over it
// would replace the device node).
void checkOutput(const std::string& input, const std::string& output) {
  std::error_code ec;
  const fs::file_status st = fs::status(output, ec);
  if (!fs::exists(st)) return;
  if (fs::equivalent(input, output, ec))
    throw Error(output, "is the input mesh; choose another -o path for the SDF");
  if (fs::is_directory(st)) throw Error(output, "is a folder, expected a file path for the SDF");
  if (!fs::is_regular_file(st))
    throw Error(output,
                "exists and is not a regular file (a device or pipe); refusing to replace it");
}

void runSdf(const SdfFlags& f) {
  const SdfBuildOptions& b = f.build;
  if (b.padding < 0) throw Error("--padding must be >= 0 cells, got " + std::to_string(b.padding));
  if (b.dim < 2 * b.padding + 3 || b.dim > 1000)
    throw Error("--dim must be in " + std::to_string(2 * b.padding + 3) + "..1000 (2*padding+3 " +
                "or more, so the object spans at least two cells), got " + std::to_string(b.dim));
  checkOutput(f.mesh, f.output);
  const Mesh mesh = io::readObj(f.mesh);
  SdfGrid layout;
  try {
    layout = sdfLayout(mesh, b);
  } catch (const Error& e) {
    throw Error(f.mesh, e.what());  // the mesh's problem (no triangles, a point, NaN vertices)
  }
  if (!isWatertight(mesh))
    Log::warn(f.mesh +
              ": the mesh is not closed and consistently oriented (an edge is not "
              "shared by exactly two opposite triangles); inside and outside come from "
              "ray crossings and may be wrong near the openings");
  const auto t0 = std::chrono::steady_clock::now();
  // A bar only where the build takes seconds (dim 100 with ~1M cells takes about one).
  const bool slow = layout.size() >= 1'000'000 || mesh.size() >= 100'000;
  std::unique_ptr<Progress> progress;
  SdfBuildOptions build = b;
  if (slow) {
    progress =
        std::make_unique<Progress>("SDF of " + f.mesh, static_cast<std::size_t>(layout.dims.z()));
    build.progress = progress.get();
  }
  const SdfGrid grid = buildSdf(mesh, build);
  progress.reset();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  io::writeSdf(f.output, grid);
  char line[256];
  std::snprintf(line, sizeof line, "%d x %d x %d cells of %.6g m (%zu triangles) in %.2f s",
                grid.dims.x(), grid.dims.y(), grid.dims.z(), grid.resolution, mesh.size(), seconds);
  Log::info("wrote " + f.output + ": " + line);
}

}  // namespace

void addSdfVerb(CLI::App& root) {
  auto f = std::make_shared<SdfFlags>();
  CLI::App* verb = root.add_subcommand(
      "sdf",
      "Compute a model's signed distance grid (dex-net's textured.sdf, as graspnetAPI's evaluator "
      "reads it) from a closed OBJ mesh");
  verb->add_option("MESH", f->mesh, "Closed, outward-oriented triangle mesh (.obj, metres)")
      ->required();
  verb->add_option("-o,--output", f->output, "The SDF file to write (text, atomically)")
      ->required();
  verb->add_option("--dim", f->build.dim,
                   "Samples along the longest bounding-box axis (GraspNet-1Billion: 100)")
      ->capture_default_str();
  verb->add_option("--padding", f->build.padding,
                   "Empty cells between the bounding box and the grid boundary")
      ->capture_default_str();
  verb->footer(
      "Values are exact distances to the nearest triangle, negative inside (winding number >= 1, "
      "so overlapping closed parts count as one solid), plus a deterministic jitter of 1 % of a "
      "cell, without which dex-net finds no contact on flat faces.");
  verb->callback([f] { runSdf(*f); });
}

}  // namespace graspscope::app
