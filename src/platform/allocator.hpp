// Process-wide malloc tuning for the rendering front ends (window, offscreen; not the calculator).
#pragma once

namespace platform {

// Keeps freed memory in the process instead of handing it back to the kernel at once. Mesa's
// llvmpipe allocates and frees its per-frame bins and vertex-buffer storage (hundreds of KiB) every
// frame; glibc's defaults return such blocks with munmap/trim and the next frame faults them in
// again page by page — on this project's virtual machines that was ≈ 6 ms of a 512² frame with a
// trail and ghosts (perf: exc_page_fault under memmove/malloc in the driver). With blocks up to
// 32 MiB served from the heap and the heap trimmed only beyond 256 MiB free, the pages stay mapped.
// Idempotent; call before the first frame.
void keep_freed_memory_mapped();

}  // namespace platform
