#pragma once
// Independent jobs run on the machine's cores. Each job writes only its own result, so what is
// computed does not depend on how many threads run it (outputs stay byte-identical with 1 or 2).
#include <cstddef>
#include <functional>

namespace forcegrid {

//! The threads parallel_for uses: FORCEGRID_THREADS when set (1 to 64), else the machine's cores,
//! at most 4.
unsigned worker_threads();

//! Calls job(0) ... job(count - 1), spread over worker_threads() threads; returns when all are done
//! and rethrows the failure of the lowest-numbered job that failed.
void parallel_for(size_t count, const std::function<void(size_t)>& job);

//! job(begin, end) over [0, count) in ranges of `chunk` (the last one shorter), spread as above:
//! for loops whose items are too small to be jobs of their own.
void parallel_ranges(size_t count, size_t chunk, const std::function<void(size_t, size_t)>& job);

}  // namespace forcegrid
