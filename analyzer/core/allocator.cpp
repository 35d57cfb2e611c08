#include "core/allocator.h"

#include <sys/mman.h>

#include <cinttypes>
#include <cstdint>
#include <cstdio>

#ifdef TIERLINT_WITH_MIMALLOC
#include <mimalloc.h>
#endif

namespace tierlint {
namespace {

// The anonymous mapping of /proc/self/maps that holds `address`, advised
// whole for transparent huge pages.
[[maybe_unused]] void AdviseHugePagesForMappingOf(void* address) {
  std::FILE* maps = std::fopen("/proc/self/maps", "r");
  if (!maps) return;
  const auto where = reinterpret_cast<uintptr_t>(address);
  char line[512];
  while (std::fgets(line, sizeof line, maps)) {
    uintptr_t start = 0, end = 0;
    if (std::sscanf(line, "%" SCNxPTR "-%" SCNxPTR, &start, &end) != 2) continue;
    if (where < start || where >= end) continue;
    // The mapping's start as a pointer: the probe's, less its offset in it.
    PreferHugePages(static_cast<char*>(address) - (where - start), end - start);
    break;
  }
  std::fclose(maps);
}

}  // namespace

void TuneAllocator() {
#ifdef TIERLINT_WITH_MIMALLOC
  // Defaults, not settings: the environment's MIMALLOC_* options win.
  mi_option_set_enabled_default(mi_option_large_os_pages, true);
  // Commit every thread's segments at once, in large pages, instead of
  // faulting in the first ones page by page (mimalloc's default spares
  // short-lived threads that memory): the compile workers and the main thread
  // all live long and touch tens of megabytes. Half the page faults again and
  // ~10% less CPU on a cold analysis.
  mi_option_set_default(mi_option_eager_commit_delay, 0);
  // Those options hold for the segments mimalloc maps from now on; the main
  // thread's first one was mapped before main() (static initializers
  // allocate) without huge pages. That segment holds everything the parent
  // builds (the report's tree, tens of megabytes on a large run): give the
  // rest of it huge pages too. Its mapping is the one holding a fresh block.
  if (mi_option_is_enabled(mi_option_large_os_pages)) {
    void* probe = mi_malloc(64);
    AdviseHugePagesForMappingOf(probe);
    mi_free(probe);
  }
#endif
}

void PreferHugePages(void* data, size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr size_t kHugePage = size_t{2} << 20;
  const size_t lead = (kHugePage - reinterpret_cast<uintptr_t>(data) % kHugePage) % kHugePage;
  if (bytes < lead + kHugePage) return;
  // Advice only: a kernel without THP refuses it, and the pages stay small.
  madvise(static_cast<char*>(data) + lead, (bytes - lead) / kHugePage * kHugePage, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace tierlint
