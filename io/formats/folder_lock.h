// graspscope: io/formats/folder_lock.h — an exclusive advisory lock on a folder, so that
// processes sharing a dataset (shards of one job) take turns at work on the same files.
#pragma once

#include <string>

namespace graspscope::io {

/// Holds flock(LOCK_EX) on a folder while it lives; waits for another holder to let go. The
/// lock goes with the process, so a killed holder never leaves the folder locked, and no lock
/// file is left in the dataset. Where the file system has no such locks (NFS refuses them on a
/// folder), the holder goes on unlocked and `locked()` says so: callers must still be safe then.
class FolderLock {
 public:
  /// Creates `folder` if missing, then waits for its lock.
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  bool locked() const { return locked_; }

 private:
  int fd_ = -1;
  bool locked_ = false;
};

}  // namespace graspscope::io
