// SIGINT, SIGTERM and SIGHUP for the whole run: cancel long work, never leave a temporary file.
#pragma once
#include <string>

namespace penumbra {

// Installs the handler for SIGINT, SIGTERM and SIGHUP (once, in main). Outside a
// CancellableScope a signal removes every registered temporary file, prints one line and
// exits with 128 + signal at once; inside one it only records the signal, and the work polls
// interruptSignal() and unwinds (a second signal exits at once, unless the run has already
// claimed its report: then it is on its way out, and the signal waits for it).
void installInterruptHandlers();

// The signal that asked the run to stop, or 0.
int interruptSignal();
// 128 + the signal (130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP); 130 when none was seen.
int interruptExitCode();
// True for the first caller only, the handler included: whoever prints the run's one
// "interrupted" line claims it first, so a second signal never prints another beside it.
bool claimInterruptReport();

// While one lives, signals are recorded, not acted on: for loops that poll interruptSignal().
class CancellableScope {
 public:
  CancellableScope();
  ~CancellableScope();
  CancellableScope(const CancellableScope&) = delete;
  CancellableScope& operator=(const CancellableScope&) = delete;
};

// A file being written under a temporary name: removed if a signal ends the run before
// unregisterTemporary. At most 16 at a time; more are not registered (and not removed).
void registerTemporary(const std::string& path);
void unregisterTemporary(const std::string& path);

// Holds SIGINT/SIGTERM/SIGHUP off for its lifetime (any thread may receive them): a signal
// that arrives meanwhile is acted on when it ends.
class SignalsHeld {
 public:
  SignalsHeld();
  ~SignalsHeld();
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;
};

}  // namespace penumbra
