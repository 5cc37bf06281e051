#include "core/common/interrupt.h"

#include <atomic>

namespace roomslam {
namespace {

std::atomic<int> g_signal{0};
std::atomic<int> g_requests{0};
static_assert(std::atomic<int>::is_always_lock_free, "used from a signal handler");

}  // namespace

int InterruptSignal() { return g_signal.load(std::memory_order_relaxed); }

int RequestInterrupt(int signal) {
  int expected = 0;
  g_signal.compare_exchange_strong(expected, signal, std::memory_order_relaxed);
  return g_requests.fetch_add(1, std::memory_order_relaxed) + 1;
}

}  // namespace roomslam
