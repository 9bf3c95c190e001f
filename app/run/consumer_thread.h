// The consumer thread of `silo run`: the frames the InSituRun publishes go through a bounded
// Blocking channel (movie mode loses no frame and keeps memory flat: the producer waits when it is
// full) to a thread that hands them to the RunConsumer (tracker, store, renderer). The thread runs
// below the simulation threads in priority. If the consumer fails, it requests a stop (so the run
// ends at the next step chunk) and drains the channel so the producer never blocks.
#pragma once
#include <exception>
#include <thread>

#include "app/frame.h"
#include "app/run_consumer.h"
#include "app/pipeline/channel.h"

namespace silo::app {

class ConsumerThread {
 public:
  explicit ConsumerThread(RunConsumer& consumer);
  ~ConsumerThread();
  void push(Frame f) { channel_.push(std::move(f)); }
  // Closes the channel and waits for the thread to consume what is queued; the consumer's
  // exception, if it failed (then rethrow it once the run's outputs are closed).
  std::exception_ptr close_and_join();

 private:
  pipeline::Channel<Frame> channel_{4, pipeline::ChannelMode::Blocking};
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace silo::app
