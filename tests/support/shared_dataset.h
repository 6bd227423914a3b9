// graspscope: tests/support/shared_dataset.h — the small synthetic dataset many suites share.
#pragma once

#include <string>

namespace graspscope::test {

/// test-output/viewer_dataset_seed5/ds: one scene, 5 objects, 2 Kinect frames, labels (seed 5).
/// ctest runs each test in its own process, so whichever comes first builds it — in a private
/// folder that is renamed into place when complete. Other processes therefore never see (or
/// copy) a half-written dataset; a process that loses the race discards its own copy.
std::string sharedSyntheticDataset();

/// A private copy of it in test-output/NAME/ds, for tests that write into a dataset (and must
/// show that a refused run leaves it as it was).
std::string sharedSyntheticDatasetCopy(const std::string& name);

}  // namespace graspscope::test
