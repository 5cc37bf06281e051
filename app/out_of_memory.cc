#include "app/out_of_memory.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <initializer_list>

namespace roomslam::app {
namespace {

// Less address space left than this is no room for the allocations a renderer or decoder makes.
constexpr std::uint64_t kHeadroomBytes = std::uint64_t{128} << 20;

// The handler runs on a stack of its own: the crash may be a stack that could not grow.
alignas(16) char signal_stack[64 * 1024];

// The process's address space in use, from /proc/self/statm (its first field, in pages), with
// async-signal-safe calls only; 0 when it cannot be read.
std::uint64_t AddressSpaceInUse() {
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char text[64];
  const ssize_t n = ::read(fd, text, sizeof(text) - 1);
  ::close(fd);
  std::uint64_t pages = 0;
  for (ssize_t i = 0; i < n && text[i] >= '0' && text[i] <= '9'; ++i) pages = pages * 10 + (text[i] - '0');
  return pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

void Write(const char* text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

void WriteNumber(std::uint64_t value) {
  char digits[24];
  int n = 0;
  do digits[n++] = static_cast<char>('0' + value % 10), value /= 10;
  while (value > 0);
  char text[24];
  for (int i = 0; i < n; ++i) text[i] = digits[n - 1 - i];
  text[n] = '\0';
  Write(text);
}

void OnCrash(int signal) {
  struct rlimit limit = {};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const std::uint64_t used = AddressSpaceInUse();
    if (used + kHeadroomBytes > limit.rlim_cur) {
      Write("roomslam: out of memory: the address space limit (ulimit -v) is ");
      WriteNumber(limit.rlim_cur >> 20);
      Write(" MB and ");
      WriteNumber(used >> 20);
      Write(" MB of it are in use; a library stopped (signal ");
      WriteNumber(static_cast<std::uint64_t>(signal));
      Write(") when an allocation failed. Raise the limit, or map at a smaller image size\n");
      ::_exit(1);
    }
  }
  // Not out of memory: the handler was installed with SA_RESETHAND, so the signal, raised again
  // (or the faulting instruction, run again), ends the process as it would have.
  ::raise(signal);
}

}  // namespace

void ReportCrashesOutOfMemory() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
  return;
#endif
#endif
  stack_t stack = {};
  stack.ss_sp = signal_stack;
  stack.ss_size = sizeof(signal_stack);
  if (::sigaltstack(&stack, nullptr) != 0) return;
  struct sigaction action = {};
  action.sa_handler = OnCrash;
  action.sa_flags = SA_ONSTACK | SA_RESETHAND | SA_NODEFER;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGSEGV, SIGBUS, SIGABRT}) ::sigaction(signal, &action, nullptr);
}

}  // namespace roomslam::app
