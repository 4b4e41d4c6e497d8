// The run's signal handler and its table of temporary files.
#include "core/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace penumbra {

namespace {

constexpr int kSlots = 16;
constexpr size_t kPathMax = 4096;

// A slot is free (0), being filled (1) or holds a path the handler may remove (2).
std::atomic<int> gSlotState[kSlots];
char gSlotPath[kSlots][kPathMax];
std::atomic<int> gSignal{0};
std::atomic<int> gCancellable{0};
std::atomic<int> gHeld{0};
std::atomic<bool> gReported{false};  // the run's one "interrupted" line is claimed

void writeStderr(const char* s) {
  ssize_t n = ::write(2, s, std::strlen(s));
  (void)n;
}

const char* signalName(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

// Async-signal-safe only: atomics, unlink, write, _exit.
[[noreturn]] void exitNow(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (gSlotState[i].load() == 2) ::unlink(gSlotPath[i]);
  writeStderr("penumbra: interrupted by ");
  writeStderr(signalName(sig));
  writeStderr("\n");
  ::_exit(128 + sig);
}

void onSignal(int sig) {
  int first = 0;
  bool again = !gSignal.compare_exchange_strong(first, sig);
  if (!again && (gCancellable.load() > 0 || gHeld.load() > 0)) return;  // acted on later
  if (gReported.exchange(true)) return;  // the run is already reporting its interrupt and exiting
  exitNow(sig);
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, s);  // one handler at a time
  sa.sa_flags = SA_RESTART;
  for (int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &sa, nullptr);
}

int interruptSignal() { return gSignal.load(); }

bool claimInterruptReport() { return !gReported.exchange(true); }

int interruptExitCode() {
  int s = gSignal.load();
  return 128 + (s ? s : SIGINT);
}

CancellableScope::CancellableScope() { ++gCancellable; }
CancellableScope::~CancellableScope() { --gCancellable; }

void registerTemporary(const std::string& path) {
  if (path.size() >= kPathMax) return;
  for (int i = 0; i < kSlots; ++i) {
    int free = 0;
    if (!gSlotState[i].compare_exchange_strong(free, 1)) continue;
    std::memcpy(gSlotPath[i], path.c_str(), path.size() + 1);
    gSlotState[i].store(2);
    return;
  }
}

void unregisterTemporary(const std::string& path) {
  for (int i = 0; i < kSlots; ++i) {
    int held = 2;
    if (gSlotState[i].load() == 2 && path == gSlotPath[i] && gSlotState[i].compare_exchange_strong(held, 1)) {
      gSlotState[i].store(0);
      return;
    }
  }
}

SignalsHeld::SignalsHeld() { ++gHeld; }

SignalsHeld::~SignalsHeld() {
  if (--gHeld == 0 && gSignal.load() != 0 && gCancellable.load() == 0 && claimInterruptReport())
    exitNow(gSignal.load());
}

}  // namespace penumbra
