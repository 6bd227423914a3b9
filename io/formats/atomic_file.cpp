// graspscope: io/formats/atomic_file.cpp
#include "io/formats/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"

namespace graspscope::io {
namespace fs = std::filesystem;

void requireFile(const std::string& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status)) throw Error(path, "no such file");
  if (fs::is_directory(status)) throw Error(path, "is a folder, expected a file");
}

std::vector<std::uint8_t> readFileBytes(const std::string& path) {
  requireFile(path);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  const auto size = static_cast<std::size_t>(in.tellg());
  std::vector<std::uint8_t> bytes(size);
  in.seekg(0);
  if (size && !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    throw Error(path, "read failed");
  return bytes;
}

void refuseNonRegularTarget(const std::string& path) {
  const fs::path target(path);
  std::error_code ec;
  // A rename over a device node, a folder or a socket would replace it (as root, -o /dev/full
  // replaced the device): only regular files, or nothing, may be at the target.
  const fs::file_status st = fs::symlink_status(target, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st) && !fs::is_symlink(st))
    throw Error(path, fs::is_directory(st)
                          ? "is a folder: give a file name to write"
                          : "is not a regular file (a device, pipe or socket): refusing to "
                            "replace it");
  if (fs::is_symlink(st) && fs::exists(target, ec) && !fs::is_regular_file(target, ec))
    throw Error(path, "links to something that is not a regular file: refusing to write it");
}

std::string temporaryFileFor(const std::string& path) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  return path + ".tmp." + std::to_string(::getpid());
}

void discardTemporary(const std::string& temporary) noexcept {
  ::unlink(temporary.c_str());
}

namespace {

// Commits `temporary` whose bytes are already on disk (fsynced by the caller).
void renameSynced(const std::string& temporary, const std::string& path) {
  try {
    refuseNonRegularTarget(path);
  } catch (...) {
    discardTemporary(temporary);
    throw;
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    discardTemporary(temporary);
    throw Error(path, "cannot replace: " + why);
  }
  // Make the rename itself durable.
  const fs::path target(path);
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace

void commitFile(const std::string& temporary, const std::string& path) {
  const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    discardTemporary(temporary);
    throw Error(path, "write failed: " + why);
  }
  ::close(fd);
  renameSynced(temporary, path);
}

void writeFileAtomic(const std::string& path, std::string_view bytes) {
  refuseNonRegularTarget(path);
  const std::string tmp = temporaryFileFor(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path, std::string("cannot write: ") + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      discardTemporary(tmp);
      throw Error(path, "write failed: " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    discardTemporary(tmp);
    throw Error(path, "write failed: " + why);
  }
  renameSynced(tmp, path);
}

}  // namespace graspscope::io
