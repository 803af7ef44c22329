#include "forcegrid/core/blas_threads.h"

#include <dlfcn.h>

#include <mutex>

namespace forcegrid {

void use_single_threaded_blas() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const char* name : {"openblas_set_num_threads", "goto_set_num_threads", "bli_thread_set_num_threads"})
      if (void* f = dlsym(RTLD_DEFAULT, name)) {
        reinterpret_cast<void (*)(int)>(f)(1);
        return;
      }
  });
}

}  // namespace forcegrid
