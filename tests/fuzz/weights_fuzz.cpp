// graspscope: tests/fuzz/weights_fuzz.cpp — GSNet weight files: graspscope's own LibTorch
// archives and graspness_implementation's torch.save checkpoints (our zip + pickle reader),
// through describeGsnetFile: the header read (zip directory, pickle, every storage's size, the
// config and epoch records) that every load starts with.
//
// The same bytes also go to the unpickler directly: inside a zip, almost every mutation of
// data.pkl breaks the member's CRC and stops at the container, so the pickle seeds
// (corpus/weights/*.pkl) reach the stack machine this way.
#include <vector>

#include "engine/gsnet/net/gsnet_model.h"
#include "engine/gsnet/net/gsnet_training.h"
#include "engine/gsnet/net/torch_pickle.h"
#include "engine/gsnet/python_pickle.h"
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
  try {
    const std::vector<char> bytes(data, data + size);
    (void)graspscope::gsnet::unpickle(bytes, "fuzz input");
  } catch (const graspscope::gsnet::TorchSaveError&) {
  }
  return 0;
}
