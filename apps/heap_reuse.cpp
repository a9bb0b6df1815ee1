#include "heap_reuse.hpp"

#include <climits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace skydome::cli {

void KeepFreedHeapForReuse() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);              // no mmap per large block: the heap serves (and keeps) them
  mallopt(M_TRIM_THRESHOLD, INT_MAX);  // nor give the heap's free top back to be faulted in again
#endif
}

}  // namespace skydome::cli
