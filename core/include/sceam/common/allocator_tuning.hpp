#pragma once

#include <malloc.h>

namespace sceam {

// Keeps freed blocks in the heap instead of returning them to the kernel. A page fault
// costs about 7 µs on these virtual machines, so a GP that allocates its n x n matrix
// afresh for every plan would otherwise spend more time faulting than computing.
// For executables' main() only (a process-wide setting; core never calls it).
inline void TuneAllocatorForLargeBuffers() {
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);
}

}  // namespace sceam
