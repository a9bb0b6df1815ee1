#pragma once
// Independent fits run side by side in the caller's TBB arena (docs/performance.md, "Session 18"):
// each fit's result does not depend on the threads, so neither do the fits'.
#include <cstddef>
#include <exception>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <vector>

namespace skydome {

/// fit(k) for k in [0, n): side by side when `parallel` (one task each), else one after the
/// other. Side by side, the lowest k's exception is rethrown once all have run, as the loop would
/// have thrown it first.
template <class Fit>
void ForEachFit(std::size_t n, bool parallel, const Fit& fit) {
  if (!parallel) {
    for (std::size_t k = 0; k < n; ++k) fit(k);
    return;
  }
  std::vector<std::exception_ptr> errors(n);
  tbb::parallel_for(
      std::size_t{0}, n,
      [&](std::size_t k) {
        try {
          fit(k);
        } catch (...) {
          errors[k] = std::current_exception();
        }
      },
      tbb::simple_partitioner());
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace skydome
