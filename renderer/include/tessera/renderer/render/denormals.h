// Flush-to-zero and denormals-are-zero on every worker thread of a task arena, as Embree
// recommends for threads that trace rays; it also makes a result independent of which thread
// computed it. Construct it on the arena before its work, keep it alive while the work runs.
#pragma once

#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_scheduler_observer.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

namespace tessera {

class DenormalsOff : public tbb::task_scheduler_observer {
 public:
  explicit DenormalsOff(tbb::task_arena& arena) : tbb::task_scheduler_observer(arena) {
    observe(true);
  }
  ~DenormalsOff() override { observe(false); }
  void on_scheduler_entry(bool) override {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }
};

}  // namespace tessera
