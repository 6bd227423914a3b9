// graspscope: tests/fuzz/mat_fuzz.cpp — a frame's meta.mat (MATLAB v5/v7 through matio):
// cls_indexes, poses, intrinsic_matrix, factor_depth.
#include "engine/frame/rgbd_frame.h"
#include "io/formats/frame_loader.h"
#include "tests/fuzz/fuzz_support.h"

GRASPSCOPE_FUZZ_FILE(".mat")

void fuzzFile(const std::string& path) {
  graspscope::RgbdFrame frame;
  graspscope::io::readMeta(path, frame);
}
