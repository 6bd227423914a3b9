// graspscope: engine/gsnet/torch_zip.cpp — PKWARE's APPNOTE 6.3: end of central directory
// (and its ZIP64 form), central directory headers, local headers; CRC-32 of stored members.
#include "engine/gsnet/torch_zip.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace graspscope::gsnet {
namespace {

constexpr std::uint32_t kEndSignature = 0x06054b50, kZip64EndSignature = 0x06064b50,
                        kZip64LocatorSignature = 0x07064b50, kCentralSignature = 0x02014b50,
                        kLocalSignature = 0x04034b50;
constexpr std::size_t kEndSize = 22, kZip64LocatorSize = 20, kZip64EndSize = 56, kCentralSize = 46,
                      kLocalSize = 30;
constexpr std::uint64_t kMaxComment = 0xffff;

std::uint64_t le(const char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

// CRC-32 (zip's polynomial), eight bytes per step ("slicing by 8"): a paper-width checkpoint
// is 60 MB, read twice by `detect`, and a byte at a time cost a quarter of a second.
std::uint32_t crc32(const char* bytes, std::size_t size) {
  static const auto table = [] {
    std::array<std::array<std::uint32_t, 256>, 8> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k)
        c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[0][i] = c;
    }
    for (std::size_t s = 1; s < 8; ++s)
      for (std::size_t i = 0; i < 256; ++i)
        t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xff];
    return t;
  }();
  const auto* p = reinterpret_cast<const unsigned char*>(bytes);
  std::size_t n = size;
  std::uint32_t c = 0xffffffffu;
  const auto word = [](const unsigned char* q) {
    return std::uint32_t{q[0]} | std::uint32_t{q[1]} << 8 | std::uint32_t{q[2]} << 16 |
           std::uint32_t{q[3]} << 24;
  };
  for (; n >= 8; p += 8, n -= 8) {
    const std::uint32_t lo = c ^ word(p), hi = word(p + 4);
    c = table[7][lo & 0xff] ^ table[6][(lo >> 8) & 0xff] ^ table[5][(lo >> 16) & 0xff] ^
        table[4][lo >> 24] ^ table[3][hi & 0xff] ^ table[2][(hi >> 8) & 0xff] ^
        table[1][(hi >> 16) & 0xff] ^ table[0][hi >> 24];
  }
  for (; n > 0; ++p, --n)
    c = table[0][(c ^ *p) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

// ZIP64 extended information (extra field 0x0001): 8-byte values, present only for the
// fields whose 32-bit slot holds 0xffffffff, in this order.
void applyZip64Extra(ZipMember& m, const char* extra, std::size_t length, bool bigSize,
                     bool bigCompressed, bool bigOffset) {
  std::size_t at = 0;
  while (at + 4 <= length) {
    const auto id = le(extra + at, 2), size = le(extra + at + 2, 2);
    const std::size_t body = at + 4;
    if (body + size > length) return;  // a damaged extra field: the fields stay as they are
    if (id == 0x0001) {
      std::size_t f = body;
      const auto take = [&](bool wanted, std::uint64_t& value) {
        if (wanted && f + 8 <= body + size) {
          value = le(extra + f, 8);
          f += 8;
        }
      };
      take(bigSize, m.size);
      take(bigCompressed, m.compressedSize);
      take(bigOffset, m.localHeaderOffset);
      return;
    }
    at = body + size;
  }
}

}  // namespace

TorchZipArchive::TorchZipArchive(const std::string& path)
    : path_(path), in_(std::make_unique<std::ifstream>(path, std::ios::binary)) {
  if (!*in_) throw TorchSaveError(path + ": cannot open the file");
  const auto fail = [&](const std::string& why) -> TorchSaveError {
    return TorchSaveError(path + ": not a complete zip archive, truncated or damaged (" + why +
                          ")");
  };
  in_->seekg(0, std::ios::end);
  fileSize_ = static_cast<std::uint64_t>(in_->tellg());
  const auto readAt = [&](std::uint64_t offset, std::size_t count) {
    if (offset > fileSize_ || count > fileSize_ - offset)
      throw fail("a record past the file's end");
    std::vector<char> buf(count);
    in_->clear();
    in_->seekg(static_cast<std::streamoff>(offset));
    in_->read(buf.data(), static_cast<std::streamsize>(count));
    if (!*in_) throw fail("a read error");
    return buf;
  };
  if (fileSize_ < kEndSize) throw fail("too short for a zip directory");
  // The end record is the last 22 bytes plus a comment of at most 64 KiB: search backwards.
  const std::uint64_t tailSize = std::min<std::uint64_t>(fileSize_, kEndSize + kMaxComment);
  const std::vector<char> tail = readAt(fileSize_ - tailSize, tailSize);
  std::int64_t end = -1;
  for (std::int64_t i = static_cast<std::int64_t>(tailSize - kEndSize); i >= 0; --i)
    if (le(tail.data() + i, 4) == kEndSignature) {
      end = i;
      break;
    }
  if (end < 0) throw fail("no end of central directory");
  const char* e = tail.data() + end;
  const std::uint64_t endOffset = fileSize_ - tailSize + static_cast<std::uint64_t>(end);
  std::uint64_t count = le(e + 10, 2), dirSize = le(e + 12, 4), dirOffset = le(e + 16, 4);
  if (le(e + 4, 2) != 0 || le(e + 6, 2) != 0 || le(e + 8, 2) != count)
    throw fail("a multi-disk archive");
  if (count == 0xffff || dirSize == 0xffffffff || dirOffset == 0xffffffff) {
    if (endOffset < kZip64LocatorSize) throw fail("a ZIP64 archive without its locator");
    const std::vector<char> loc = readAt(endOffset - kZip64LocatorSize, kZip64LocatorSize);
    if (le(loc.data(), 4) != kZip64LocatorSignature) throw fail("no ZIP64 locator");
    const std::vector<char> z = readAt(le(loc.data() + 8, 8), kZip64EndSize);
    if (le(z.data(), 4) != kZip64EndSignature) throw fail("no ZIP64 end of central directory");
    count = le(z.data() + 32, 8);
    dirSize = le(z.data() + 40, 8);
    dirOffset = le(z.data() + 48, 8);
  }
  // Every header is at least 46 bytes: a count the directory cannot hold is damage, and
  // refusing it first keeps a forged count from reserving memory.
  if (dirOffset > fileSize_ || dirSize > fileSize_ - dirOffset || count > dirSize / kCentralSize)
    throw fail("a central directory outside the file");
  const std::vector<char> dir = readAt(dirOffset, static_cast<std::size_t>(dirSize));
  members_.reserve(static_cast<std::size_t>(count));
  std::size_t at = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    if (at + kCentralSize > dir.size() || le(dir.data() + at, 4) != kCentralSignature)
      throw fail("a damaged central directory header");
    const char* h = dir.data() + at;
    ZipMember m;
    m.flags = static_cast<std::uint16_t>(le(h + 8, 2));
    m.method = static_cast<std::uint16_t>(le(h + 10, 2));
    m.crc32 = static_cast<std::uint32_t>(le(h + 16, 4));
    m.compressedSize = le(h + 20, 4);
    m.size = le(h + 24, 4);
    m.localHeaderOffset = le(h + 42, 4);
    const std::size_t nameLength = le(h + 28, 2), extraLength = le(h + 30, 2),
                      commentLength = le(h + 32, 2);
    const std::size_t next = at + kCentralSize + nameLength + extraLength + commentLength;
    if (next > dir.size()) throw fail("a central directory header past the directory");
    m.name.assign(h + kCentralSize, nameLength);
    applyZip64Extra(m, h + kCentralSize + nameLength, extraLength, m.size == 0xffffffff,
                    m.compressedSize == 0xffffffff, m.localHeaderOffset == 0xffffffff);
    if (m.localHeaderOffset > fileSize_ || m.compressedSize > fileSize_ - m.localHeaderOffset)
      throw fail("member " + m.name.substr(0, 100) + " lies outside the file");
    byName_.emplace(m.name, members_.size());
    members_.push_back(std::move(m));
    at = next;
  }
  if (!members_.empty()) {
    const std::string& first = members_.front().name;
    const auto slash = first.find('/');
    if (slash != std::string::npos) folder_ = first.substr(0, slash);
  }
}

const ZipMember* TorchZipArchive::find(const std::string& name) const {
  const auto it = byName_.find(folder_.empty() ? name : folder_ + "/" + name);
  return it == byName_.end() ? nullptr : &members_[it->second];
}

std::vector<char> TorchZipArchive::read(const std::string& name) const {
  const ZipMember* m = find(name);
  if (!m) throw TorchSaveError(path_ + ": the archive has no " + name);
  std::vector<char> bytes(static_cast<std::size_t>(
      std::min<std::uint64_t>(m->size, fileSize_)));  // a larger size is refused by readInto
  readInto(name, bytes.data());
  return bytes;
}

void TorchZipArchive::readInto(const std::string& name, char* out) const {
  const ZipMember* m = find(name);
  if (!m) throw TorchSaveError(path_ + ": the archive has no " + name);
  const auto fail = [&](const std::string& why) {
    return TorchSaveError(path_ + ": cannot read the archive's " + name + " (" + why + ")");
  };
  if (m->flags & 1) throw fail("encrypted");
  if (m->method != 0)
    throw fail("compressed with method " + std::to_string(m->method) +
               "; PyTorch stores its members uncompressed");
  if (m->size != m->compressedSize) throw fail("its sizes disagree");
  std::array<char, kLocalSize> local{};
  if (m->localHeaderOffset > fileSize_ || kLocalSize > fileSize_ - m->localHeaderOffset)
    throw fail("its header runs past the file's end");
  in_->clear();
  in_->seekg(static_cast<std::streamoff>(m->localHeaderOffset));
  in_->read(local.data(), local.size());
  if (!*in_ || le(local.data(), 4) != kLocalSignature) throw fail("no local header");
  const std::uint64_t data =
      m->localHeaderOffset + kLocalSize + le(local.data() + 26, 2) + le(local.data() + 28, 2);
  if (data > fileSize_ || m->size > fileSize_ - data) throw fail("it runs past the file's end");
  in_->seekg(static_cast<std::streamoff>(data));
  in_->read(out, static_cast<std::streamsize>(m->size));
  if (!*in_) throw fail("a read error");
  if (crc32(out, static_cast<std::size_t>(m->size)) != m->crc32)
    throw fail("CRC-32 mismatch: the file is damaged");
}

void TorchZipArchive::checkLibTorchCanOpen() const {
  if (members_.empty()) throw TorchSaveError(path_ + ": an empty zip archive");
  if (folder_.empty())
    throw TorchSaveError(path_ + ": not a PyTorch archive (its first member, " +
                         members_.front().name.substr(0, 100) + ", is not in a folder)");
  const std::string record = has(".data/version") ? ".data/version" : "version";
  const std::vector<char> text = read(record);
  // LibTorch parses it with std::stoull; digits only keeps signs, blanks and overflow out.
  std::uint64_t version = 0;
  std::size_t digits = 0;
  while (digits < text.size() && digits < 4 && text[digits] >= '0' && text[digits] <= '9')
    version = version * 10 + static_cast<std::uint64_t>(text[digits++] - '0');
  const bool rest = digits == text.size() || text[digits] == '\n';
  if (digits == 0 || !rest || version < 1 || version > 10)
    throw TorchSaveError(path_ + ": the archive's " + record +
                         " record is not a format version "
                         "LibTorch 1.13 reads (1 to 10)");
}

}  // namespace graspscope::gsnet
