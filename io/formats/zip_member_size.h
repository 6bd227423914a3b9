// graspscope: io/formats/zip_member_size.h — the uncompressed size of a zip member, checked before
// anything is allocated for it. A damaged or hostile .npz can declare any size in its
// directory (the fuzzers found members "holding" exabytes, which ended in bad_alloc or the
// OOM killer); deflate cannot expand data by more than ~1032:1, so a declared size beyond
// that of the compressed bytes is a corrupt archive, whatever it says.
#pragma once

#include <zip.h>

#include <cstdint>
#include <string>

#include "engine/core/error.h"

namespace graspscope::io {

/// Deflate's largest possible expansion (RFC 1951 worst case ~1032:1), with headroom.
constexpr std::uint64_t kMaxDeflateRatio = 1100;

/// The member's declared uncompressed size; throws graspscope::Error naming `source` when the
/// archive does not know it or declares more than its compressed bytes can hold.
inline std::uint64_t checkedMemberSize(zip_t* archive, const std::string& member,
                                       const std::string& source) {
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat(archive, member.c_str(), 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE))
    throw Error(source, "member size is unknown (a damaged archive)");
  if (st.valid & ZIP_STAT_COMP_SIZE) {
    const bool stored = (st.valid & ZIP_STAT_COMP_METHOD) && st.comp_method == ZIP_CM_STORE;
    const std::uint64_t most =
        stored ? st.comp_size : st.comp_size * kMaxDeflateRatio + std::uint64_t{4096};
    if (st.size > most)
      throw Error(source, "declares " + std::to_string(st.size) + " bytes from " +
                              std::to_string(st.comp_size) +
                              " compressed bytes, more than they can hold: the archive is "
                              "corrupt");
  }
  return st.size;
}

}  // namespace graspscope::io
