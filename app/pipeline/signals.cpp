#include "app/pipeline/signals.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <ctime>
#include <system_error>

namespace silo::pipeline {
namespace {

// Only lock-free atomics may be touched from a signal handler.
static_assert(std::atomic<bool>::is_always_lock_free);
static_assert(std::atomic<int>::is_always_lock_free);
static_assert(std::atomic<std::int64_t>::is_always_lock_free);

std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
std::atomic<std::int64_t> g_time_ns{-1};

std::int64_t monotonic_ns() {
  // clock_gettime is on POSIX's list of async-signal-safe functions.
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

// Records the first request only; later ones leave the signal and time untouched.
void record_request(int signal_number) {
  bool expected = false;
  if (g_requested.compare_exchange_strong(expected, true)) {
    g_signal.store(signal_number);
    g_time_ns.store(monotonic_ns());
  }
}

extern "C" void on_stop_signal(int signal_number) {
  const int saved_errno = errno;  // a handler must not clobber errno
  record_request(signal_number);
  errno = saved_errno;
}

void set_action(int signal_number, void (*handler)(int), int flags) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  action.sa_flags = flags;
  if (sigaction(signal_number, &action, nullptr) != 0)
    throw std::system_error(errno, std::generic_category(), "sigaction");
}

}  // namespace

void install_stop_handlers() {
  // SA_RESETHAND: the second signal gets the default action. SA_RESTART: blocking syscalls resume.
  set_action(SIGINT, on_stop_signal, SA_RESETHAND | SA_RESTART);
  set_action(SIGTERM, on_stop_signal, SA_RESETHAND | SA_RESTART);
}

void uninstall_stop_handlers() {
  set_action(SIGINT, SIG_DFL, 0);
  set_action(SIGTERM, SIG_DFL, 0);
}

bool stop_requested() { return g_requested.load(std::memory_order_relaxed); }

void request_stop() { record_request(0); }

int stop_signal() { return g_requested.load() ? g_signal.load() : 0; }

double stop_time_s() {
  const std::int64_t ns = g_requested.load() ? g_time_ns.load() : -1;
  return ns < 0 ? -1.0 : static_cast<double>(ns) * 1e-9;
}

double monotonic_now_s() { return static_cast<double>(monotonic_ns()) * 1e-9; }

void clear_stop_request() {
  g_signal.store(0);
  g_time_ns.store(-1);
  g_requested.store(false);
}

}  // namespace silo::pipeline
