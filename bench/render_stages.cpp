// graspscope: bench/render_stages.cpp — where the time of `graspscope render` goes, stage by
// stage, on the real GraspNet frame at 1280×720 (../shared/data/graspnet-baseline), plus the
// whole process. Prints Markdown rows for docs/benchmarks.md.
//
// usage: bench_render_stages [FRAME_DIR] [GRASPSCOPE_BINARY] [REPEATS]
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "app/cli/huge_pages.h"
#include "bench/bench_args.h"
#include "bench/bench_timer.h"
#include "engine/frame/rgbd_frame.h"
#include "engine/scene/point_style.h"
#include "io/formats/frame_loader.h"
#include "io/formats/png_io.h"
#include "viewer/picture_renderer.h"
#include "viewer/render/backend.h"
#include "viewer/render/renderer.h"

using namespace graspscope;
using bench::printRow;
using bench::timeRepeated;

int main(int argc, char** argv) {
  bench::checkBenchArgs(
      argc, argv, "Times each stage of render on the real frame, in process and as the CLI.",
      {{"FRAME_DIR", bench::BenchArg::Kind::Path, "../shared/data/graspnet-baseline"},
       {"BINARY", bench::BenchArg::Kind::Path, "the graspscope CLI (default build/bin/graspscope)"},
       {"REPEATS", bench::BenchArg::Kind::Count, "runs per case (default 10)"}});
  // Same memory set-up as the CLI, so the in-process stages add up to the process time.
  app::reexecWithHugePages(argc, argv);
  const std::string frameDir = argc > 1 ? argv[1] : GRASPSCOPE_SHARED_DIR "/data/graspnet-baseline";
  const std::string binary = argc > 2 ? argv[2] : GRASPSCOPE_BINARY;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 10;
  if (!std::filesystem::exists(frameDir)) {
    std::fprintf(stderr, "no frame folder at %s\n", frameDir.c_str());
    return 1;
  }
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  bench::printHeader("render stages, real frame 1280x720, " + std::to_string(repeats) +
                     " runs, GLIBC_TUNABLES=" + (tunables ? tunables : "(unset)"));
  const io::FrameFiles files = io::frameFolderFiles(frameDir);
  RgbdFrame frame;
  printRow("load (PNG decode + meta.mat)",
           timeRepeated(repeats, [&] { frame = io::loadFrame(files); }));
  BackProjection bp;
  printRow("back-project (513,688 points)",
           timeRepeated(repeats, [&] { bp = backProject(frame); }));

  std::unique_ptr<PictureRenderer> r;
  printRow("EGL init + shader compile", timeRepeated(std::max(3, repeats / 3), [&] {
             r.reset();
             r = std::make_unique<PictureRenderer>();
           }));
  PictureStyle picture;
  picture.points.pointSize = 1;
  const ResolvedPointStyle style = resolvePointStyle(bp.cloud, picture, frameDir);
  const ViewSpec view = sensorView(frame.intrinsics);
  printRow("upload", timeRepeated(repeats, [&] { r->setCloud(bp.cloud); }));
  printRow("first draw (includes shader JIT)", timeRepeated(1, [&] {
             r->renderer().draw(style, view, picture.background);
             r->backend().finish();
           }));
  printRow("draw (rgb, 1 px, glFinish)", timeRepeated(repeats, [&] {
             r->renderer().draw(style, view, picture.background);
             r->backend().finish();
           }));
  ImageRgba8 image;
  printRow("read-back (glReadPixels + flip)",
           timeRepeated(repeats, [&] { image = r->backend().readPixels(); }));
  std::vector<std::uint8_t> png;
  printRow("PNG encode (libpng level 1)",
           timeRepeated(repeats, [&] { png = io::encodePng(image); }));

  PictureStyle depthPicture = picture;
  depthPicture.points.source = ColorSource::Field;
  depthPicture.points.field = "depth";
  const ResolvedPointStyle depthStyle = resolvePointStyle(bp.cloud, depthPicture, frameDir);
  r->render(depthStyle, depthPicture, view);
  printRow("draw + legend (depth, viridis)",
           timeRepeated(repeats, [&] { r->render(depthStyle, depthPicture, view); }));
  r.reset();

  const std::string out =
      (std::filesystem::temp_directory_path() / "graspscope_bench.png").string();
  const std::string cmd = binary + " -q render " + frameDir + " -o " + out;
  printRow("whole process: graspscope render (rgb, sensor)", timeRepeated(repeats, [&] {
             if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "render failed\n");
           }));
  const std::string cmdDepth = binary + " -q render " + frameDir + " --color depth -o " + out;
  printRow("whole process: graspscope render (depth + legend)", timeRepeated(repeats, [&] {
             if (std::system(cmdDepth.c_str()) != 0) std::fprintf(stderr, "render failed\n");
           }));
  return 0;
}
