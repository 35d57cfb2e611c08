#include "core/allocator.h"

#ifdef TIERLINT_WITH_MIMALLOC
#include <mimalloc.h>
#endif

namespace tierlint {

void TuneAllocator() {
#ifdef TIERLINT_WITH_MIMALLOC
  // A default, not a setting: the environment's MIMALLOC_* options win.
  mi_option_set_enabled_default(mi_option_large_os_pages, true);
#endif
}

}  // namespace tierlint
