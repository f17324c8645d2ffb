// tempfiles.cpp: the registry of live temporary files and the signal handlers that remove them.
#include "tempfiles.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace gk {
namespace {

// State of a slot: free, being filled in (not yet visible to the handler), or live.
enum : int { kFree = 0, kFilling = 1, kLive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  int dir = AT_FDCWD;
  char path[kMaxTempPath];
};

Slot gSlots[kMaxTempFiles];  // static storage: nothing is allocated in the handler
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

extern "C" void cleanupAndDie(int sig) {
  const int savedErrno = errno;
  for (Slot& s : gSlots)
    if (s.state.load(std::memory_order_acquire) == kLive) ::unlinkat(s.dir, s.path, 0);
  // Die of the same signal, so that the parent sees how the run ended.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, sig);
  ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(sig);
  errno = savedErrno;
  ::_exit(128 + sig);  // only if the signal did not end the process
}

}  // namespace

int registerTempFile(const char* path) { return registerTempFile(AT_FDCWD, path); }

int registerTempFile(int dir, const char* path) {
  const size_t n = std::strlen(path);
  if (n >= kMaxTempPath) return -1;
  for (size_t i = 0; i < kMaxTempFiles; ++i) {
    int expected = kFree;
    if (gSlots[i].state.compare_exchange_strong(expected, kFilling, std::memory_order_acq_rel)) {
      std::memcpy(gSlots[i].path, path, n + 1);
      gSlots[i].dir = dir;
      gSlots[i].state.store(kLive, std::memory_order_release);
      return static_cast<int>(i);
    }
  }
  return -1;
}

void unregisterTempFile(int slot) {
  if (slot < 0 || static_cast<size_t>(slot) >= kMaxTempFiles) return;
  gSlots[slot].state.store(kFree, std::memory_order_release);
}

size_t liveTempFiles() {
  size_t n = 0;
  for (const Slot& s : gSlots) n += s.state.load(std::memory_order_acquire) == kLive;
  return n;
}

void installTempFileCleanup() {
  static std::atomic<bool> done{false};
  if (done.exchange(true)) return;
  ::signal(SIGXFSZ, SIG_IGN);
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction sa {};
    sa.sa_handler = cleanupAndDie;
    sigemptyset(&sa.sa_mask);
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    ::sigaction(sig, &sa, nullptr);
  }
}

}  // namespace gk
