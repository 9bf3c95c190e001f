#include "app/run/consumer_thread.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "app/pipeline/signals.h"

namespace silo::app {

ConsumerThread::ConsumerThread(RunConsumer& consumer)
    : thread_([this, &consumer] {
        // Below the simulation threads in priority (and so the ffmpeg child it starts): on a machine whose
        // cores the simulation fills, the drawing waits for them rather than stalling an OpenMP team.
        setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
        try {
          while (auto f = channel_.pop()) consumer.consume(*f);
        } catch (...) {
          error_ = std::current_exception();
          pipeline::request_stop();
          while (channel_.pop()) {
          }
        }
      }) {}

ConsumerThread::~ConsumerThread() {
  if (thread_.joinable()) close_and_join();
}

std::exception_ptr ConsumerThread::close_and_join() {
  channel_.close();
  if (thread_.joinable()) thread_.join();
  return error_;
}

}  // namespace silo::app
