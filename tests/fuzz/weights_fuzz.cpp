// graspscope: tests/fuzz/weights_fuzz.cpp — GSNet weight files: graspscope's own LibTorch
// archives and graspness_implementation's torch.save checkpoints (our zip + pickle reader),
// through describeGsnetFile, which `graspscope info`/`detect --model` call first.
#include "engine/gsnet/net/gsnet_model.h"
#include "engine/gsnet/net/gsnet_training.h"
#include "engine/gsnet/net/torch_pickle.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = graspscope::fuzz::scratchPath(".pt");
  graspscope::fuzz::writeScratch(path, data, size);
  try {
    (void)graspscope::gsnet::describeGsnetFile(path);
  } catch (const graspscope::Error&) {
  } catch (const graspscope::gsnet::GsnetFileError&) {
  } catch (const graspscope::gsnet::TorchSaveError&) {
  }
  return 0;
}
