// graspscope: tests/fuzz/pickle_fuzz.cpp — the pickle of graspness_implementation's torch.save
// checkpoints (data.pkl), through the torch-free unpickler that readTorchSave uses. Inside a zip
// almost every mutation breaks the member's CRC and stops at the container, so the stack machine
// is fuzzed on bare pickles; the container is LibTorch's own reader (fuzz_weights, GCC builds).
#include <vector>

#include "engine/gsnet/python_pickle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const std::vector<char> bytes(data, data + size);
    (void)graspscope::gsnet::unpickle(bytes, "fuzz input");
  } catch (const graspscope::gsnet::TorchSaveError&) {
  }
  return 0;
}
