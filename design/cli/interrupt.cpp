#include "cli/interrupt.hpp"

#include <algorithm>
#include <csignal>
#include <cstring>
#include <unistd.h>

namespace truckopt {
namespace {

// Prepared before the handler is installed: a handler may only call async-signal-safe
// functions (write, _exit), never allocate.
char message[4096];
std::size_t message_length = 0;

extern "C" void on_interrupt(int signal) {
  if (message_length > 0) {
    ssize_t ignored = ::write(STDERR_FILENO, message, message_length);
    (void)ignored;
  }
  ::_exit(128 + signal);
}

}  // namespace

std::string resume_command(const std::string& command, const StudyArgs& a, const std::string& folder) {
  std::string c = "Resume with: truckopt " + command + " " + a.study;
  for (const std::string& o : a.overrides) c += " --set '" + o + "'";
  return c + " --out " + folder + " --resume";
}

void resume_on_interrupt(const std::string& resume) {
  const std::string m = "\ntruckopt: interrupted; finished evaluations are kept. " + resume + "\n";
  message_length = std::min(m.size(), sizeof message);
  std::memcpy(message, m.data(), message_length);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace truckopt
