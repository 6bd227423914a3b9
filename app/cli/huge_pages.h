// graspscope: app/cli/huge_pages.h
#pragma once

namespace graspscope::app {

/// Re-executes the process once with glibc's `glibc.malloc.hugetlb=1` tunable when the kernel
/// offers transparent huge pages on request (THP "madvise" mode, Debian's default).
///
/// Why: Mesa's llvmpipe bins every point of a draw into freshly allocated memory; on the VMs
/// we run on, first-touch page faults made the first draw of the real frame (513,688 points)
/// take ~375 ms instead of ~55 ms, and the whole `render` 0.85 s instead of 0.42 s
/// (docs/benchmarks.md). Tunables are read only at process start, hence the re-exec; it costs
/// one exec of a binary that links no heavy library. GRASPSCOPE_NO_HUGEPAGES=1 disables it.
void reexecWithHugePages(int argc, char** argv);

}  // namespace graspscope::app
