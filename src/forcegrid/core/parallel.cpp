#include "forcegrid/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <string>
#include <thread>
#include <vector>

namespace forcegrid {

unsigned worker_threads() {
  if (const char* given = std::getenv("FORCEGRID_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(given, &end, 10);
    if (end != given && *end == '\0' && n >= 1 && n <= 64) return static_cast<unsigned>(n);
  }
  return std::clamp(std::thread::hardware_concurrency(), 1u, 4u);
}

void parallel_for(size_t count, const std::function<void(size_t)>& job) {
  std::vector<std::exception_ptr> failure(count);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t j; (j = next++) < count;) try {
        job(j);
      } catch (...) {
        failure[j] = std::current_exception();
      }
  };
  const size_t threads = std::min<size_t>(worker_threads(), count);
  if (threads <= 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (size_t w = 0; w < threads; ++w) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  for (auto& f : failure)
    if (f) std::rethrow_exception(f);
}

void parallel_ranges(size_t count, size_t chunk, const std::function<void(size_t, size_t)>& job) {
  parallel_for((count + chunk - 1) / chunk, [&](size_t c) { job(c * chunk, std::min(count, (c + 1) * chunk)); });
}

}  // namespace forcegrid
