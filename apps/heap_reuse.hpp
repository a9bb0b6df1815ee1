#pragma once
// The process's heap, tuned for a run that makes the same large per-image arrays image after
// image (docs/performance.md, "Fixed costs cut").

namespace skydome::cli {

/// With glibc, large blocks are no longer mapped afresh per allocation and unmapped when freed:
/// every image would fault its arrays' pages in again (most of a run's system time). Freed
/// memory is kept in the heap and reused instead. Does nothing with another C library.
void KeepFreedHeapForReuse();

}  // namespace skydome::cli
