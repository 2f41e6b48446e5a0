#include "platform/allocator.hpp"

#include <cstdlib>  // first: defines __GLIBC__ (through <features.h>) for the test below

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace platform {

void keep_freed_memory_mapped() {
#if defined(__GLIBC__)
  static const bool done = [] {
    // Measured (render bench, 512² with a trail and ghosts, calling thread's CPU): 5.4 ms as is,
    // 2.2 ms with the trim threshold alone, 1.7 ms with both; the mmap threshold alone makes it worse.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // fixed, which also stops glibc adapting it
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    return true;
  }();
  (void)done;
#endif
}

}  // namespace platform
