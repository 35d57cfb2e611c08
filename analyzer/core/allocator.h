// The process's memory allocator, tuned for how tierlint allocates: glslang and
// spirv-opt make and drop millions of small objects, and the compile workers
// touch hundreds of megabytes of fresh memory each.
#pragma once

namespace tierlint {

// Call first thing in main(). With mimalloc linked (CMake option
// TIERLINT_MIMALLOC), asks it for 2 MiB pages where the kernel gives them
// (transparent huge pages in "madvise" or "always" mode): a cold analysis took
// half as many page faults and ~10% less CPU. MIMALLOC_LARGE_OS_PAGES=0 in the
// environment still turns it off. Without mimalloc it does nothing.
void TuneAllocator();

}  // namespace tierlint
