// graspscope: io/formats/atomic_file.h
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace graspscope::io {

/// Writes `bytes` to `path` so that a crash or kill at any moment leaves either the old file or
/// the complete new one: a temporary file beside it, fsync, rename, fsync of the folder.
/// Creates missing parent folders. Throws graspscope::Error naming the path.
/// Throws graspscope::Error when `path` exists and is not a regular file (or a link to one): a
/// folder, device, pipe or socket. Every writer calls it before its rename, which would replace
/// such a node.
void refuseNonRegularTarget(const std::string& path);

void writeFileAtomic(const std::string& path, std::string_view bytes);
inline void writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  writeFileAtomic(path,
                  std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

/// The temporary file a writer fills before commitFile(): beside `path` (one file system, so
/// the rename is atomic), named for this process; `path`'s missing parent folders are created.
std::string temporaryFileFor(const std::string& path);

/// Makes a complete temporary file `path`, so that a crash or kill at any moment leaves the old
/// file or the new one: fsync of the file, a check that `path` is no folder or device, rename,
/// fsync of the folder. The temporary file is removed on any failure. Every writer ends here
/// (writeFileAtomic, npz, npy streams, MAT files).
void commitFile(const std::string& temporary, const std::string& path);

/// Removes the temporary file of a write that failed (nothing if it is gone).
void discardTemporary(const std::string& temporary) noexcept;

/// Reads a whole file; throws graspscope::Error ("no such file", "is a folder", ...).
std::vector<std::uint8_t> readFileBytes(const std::string& path);

/// Throws graspscope::Error unless `path` names an existing regular file.
void requireFile(const std::string& path);

}  // namespace graspscope::io
