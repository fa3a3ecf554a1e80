#include "engine/image/interrupt_cleanup.h"

#include <signal.h>
#include <unistd.h>

#include <cstring>

#include "engine/image/atomic_file.h"

namespace spec::image {
namespace {

const char* programName = "";

void writeStderr(const char* text) {
  // Nothing to do if stderr is gone; the handler must not block or allocate.
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, text, std::strlen(text));
}

// Only async-signal-safe calls: unlink, write, sigaction, raise.
void onInterrupt(int signal) {
  removeTemporaryFiles();
  writeStderr(programName);
  writeStderr(signal == SIGINT ? ": interrupted by SIGINT" : ": interrupted by SIGTERM");
  writeStderr(" (no partial output is left)\n");
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  ::sigaction(signal, &fallback, nullptr);
  ::raise(signal);  // blocked until this handler returns, then the default action ends the process
}

}  // namespace

void installInterruptCleanup(const char* program) {
  programName = program;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);  // one handler at a time, whichever signal came first
  sigaddset(&action.sa_mask, SIGTERM);
  for (int signal : {SIGINT, SIGTERM}) ::sigaction(signal, &action, nullptr);
}

}  // namespace spec::image
