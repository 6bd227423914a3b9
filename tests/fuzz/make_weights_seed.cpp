// graspscope: tests/fuzz/make_weights_seed.cpp — writes the graspscope-format seed of the weights
// harness (tests/fuzz/corpus/weights/graspscope_header.pt): the records saveGsnet writes
// (format, config, epoch) around an almost empty "model" archive. A real small network is
// megabytes; describeGsnetFile reads only these records, so a few KB reach all of its code.
// Built in build-fuzz-gcc (it needs LibTorch); run once by hand when the format changes:
//   cmake --build build-fuzz-gcc --target make_weights_seed && build-fuzz-gcc/bin/make_weights_seed
//   tests/fuzz/corpus/weights/graspscope_header.pt
#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/gsnet/net/gsnet_model.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_weights_seed OUT.pt\n");
    return 2;
  }
  const graspscope::gsnet::GsnetConfig c = graspscope::gsnet::GsnetConfig::small();
  // The order of gsnet_model.cpp's encodeConfig (radius in micrometres).
  std::vector<std::int64_t> cfg{c.backbone.inChannels, c.backbone.initDim};
  for (int p : c.backbone.planes)
    cfg.push_back(p);
  cfg.insert(cfg.end(), {c.backbone.outChannels, c.numView, c.cropDim, c.numAngle, c.numDepth,
                         static_cast<std::int64_t>(std::llround(c.cylinderRadius * 1e6))});
  torch::serialize::OutputArchive archive, model;
  archive.write("gsnet_format",
                torch::tensor({std::int64_t{0x4753'4e45'5431}, std::int64_t{1}}, torch::kLong));
  archive.write("gsnet_config", torch::tensor(cfg, torch::kLong));
  archive.write("gsnet_epoch", torch::tensor({std::int64_t{7}}, torch::kLong));
  model.write("w", torch::ones({2, 2}));
  archive.write("model", model);
  archive.save_to(argv[1]);
  return 0;
}
