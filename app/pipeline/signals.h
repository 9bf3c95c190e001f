// Stop requests: SIGINT/SIGTERM handlers that ask the run to stop cleanly.
//
// The handler only does async-signal-safe things: it stores the signal number and the CLOCK_MONOTONIC
// time into lock-free atomics. The simulation loop polls stop_requested() (one relaxed atomic load),
// finishes its step, closes the channels, and the store flushes; a clean stop loses nothing.
// The handlers are installed with SA_RESETHAND: the first Ctrl-C asks politely, a second one gets
// the default action (the process dies), so a stuck run can still be interrupted.
#pragma once

namespace silo::pipeline {

/// Install the SIGINT and SIGTERM handlers (again after a previous signal reset them). Throws
/// std::system_error if sigaction fails.
void install_stop_handlers();

/// Restore the default actions for SIGINT and SIGTERM.
void uninstall_stop_handlers();

/// True once a stop was asked for, by a signal or by request_stop().
bool stop_requested();

/// Ask for a stop from code (e.g. the GUI's quit button); records signal 0.
void request_stop();

/// The signal that asked for the stop (SIGINT, SIGTERM), 0 if it was request_stop() or none yet.
int stop_signal();

/// CLOCK_MONOTONIC time of the (first) stop request in seconds, or a negative value if none.
double stop_time_s();

/// CLOCK_MONOTONIC now, in seconds (the clock stop_time_s() uses).
double monotonic_now_s();

/// Forget any stop request (tests, or a GUI that starts a new run).
void clear_stop_request();

}  // namespace silo::pipeline
