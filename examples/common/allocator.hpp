#pragma once
/// @file
/// Process-wide allocator settings for the training programs. Eigen's matrix products take their
/// blocking workspace from the heap once it exceeds 128 KiB (256-wide layers), and glibc's default
/// thresholds then return it to the kernel after each product and fault it in again on the next:
/// measured on a 3000-step hopper TD3 run with 256-256 networks, 59 s wall (17 s system) with the
/// defaults against 29 s (0.05 s system) with these settings. A program-level choice, so the
/// library headers never make it.

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace udil::examples {

/// Keep large blocks in the heap and freed memory with the process (glibc; elsewhere a no-op).
inline void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
#endif
}

}  // namespace udil::examples
