#include "core/allocator.h"

#ifdef TIERLINT_WITH_MIMALLOC
#include <mimalloc.h>
#endif

namespace tierlint {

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
#endif
}

}  // namespace tierlint
