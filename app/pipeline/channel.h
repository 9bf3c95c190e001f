// Channel<T>: a bounded queue between the simulation thread (producer) and a consumer thread.
//
// Design. One mutex and two condition variables; the queue never holds more than `capacity` items.
// Two modes, chosen at construction:
//  - Blocking (movie mode): push() waits while the queue is full. No item is ever lost and memory is
//    bounded by capacity items; a slow consumer slows the producer down.
//  - Latest (live mode): push() never waits. When the queue is full the oldest unconsumed item is
//    dropped (and counted) to make room, so the consumer always sees the newest items and the
//    simulation never waits for drawing. With capacity 1 the consumer gets exactly the newest item.
// close() wakes every waiter: a blocked push() returns false (item not enqueued), pop() keeps
// returning the items already queued and then std::nullopt ("closed and drained").
// Alternatives weighed: a lock-free ring buffer buys nothing at a frame every ~10-100 ms and makes the
// Latest drop policy and close() much harder to get right; one mutex is easy to check under TSan.
// Two consumers of every item (renderer and store) are one consumer thread doing both in order (app/run_consumer.h).
#pragma once
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>

namespace silo::pipeline {

/// What push() does when the queue is full.
enum class ChannelMode {
  Blocking,  ///< wait for room (no loss, movie mode)
  Latest,    ///< drop the oldest queued item (never waits, live mode)
};

/// Counters of a channel's life so far (a consistent snapshot taken under the lock).
struct ChannelStats {
  std::uint64_t pushed = 0;         ///< items accepted by push()
  std::uint64_t popped = 0;         ///< items handed out by pop()/try_pop()
  std::uint64_t dropped = 0;        ///< items discarded by Latest mode to make room
  std::uint64_t rejected = 0;       ///< push() calls refused because the channel was closed
  std::uint64_t blocked_pushes = 0; ///< push() calls that had to wait for room (Blocking mode)
  std::size_t size = 0;             ///< items queued now
  std::size_t max_size = 0;         ///< largest queue length ever observed (never exceeds capacity)
  int waiting_producers = 0;        ///< push() calls waiting for room right now
  int waiting_consumers = 0;        ///< pop() calls waiting for an item right now
};

/// Bounded multi-producer multi-consumer queue with Blocking or Latest overflow policy.
template <class T>
class Channel {
 public:
  /// A channel holding at most `capacity` (>= 1) items.
  Channel(std::size_t capacity, ChannelMode mode) : capacity_(capacity), mode_(mode) {
    if (capacity_ == 0) throw std::invalid_argument("Channel capacity must be at least 1");
  }
  Channel(const Channel&) = delete;
  Channel& operator=(const Channel&) = delete;

  /// Enqueue an item. Blocking mode waits for room; Latest mode drops the oldest item if full.
  /// Returns false (and discards the item) if the channel is closed, including while waiting.
  bool push(T item) {
    std::unique_lock lock(mutex_);
    if (closed_) {
      ++stats_.rejected;
      return false;
    }
    if (queue_.size() >= capacity_) {
      if (mode_ == ChannelMode::Latest) {
        // The newest item wins: discard from the front until there is room for one more.
        while (queue_.size() >= capacity_) {
          queue_.pop_front();
          ++stats_.dropped;
        }
      } else {
        ++stats_.blocked_pushes;
        ++stats_.waiting_producers;
        not_full_.wait(lock, [&] { return closed_ || queue_.size() < capacity_; });
        --stats_.waiting_producers;
        if (closed_) {
          ++stats_.rejected;
          return false;
        }
      }
    }
    queue_.push_back(std::move(item));
    ++stats_.pushed;
    if (queue_.size() > stats_.max_size) stats_.max_size = queue_.size();
    lock.unlock();
    not_empty_.notify_one();
    return true;
  }

  /// Dequeue the oldest item, waiting for one; std::nullopt once the channel is closed and drained.
  std::optional<T> pop() {
    std::unique_lock lock(mutex_);
    ++stats_.waiting_consumers;
    not_empty_.wait(lock, [&] { return closed_ || !queue_.empty(); });
    --stats_.waiting_consumers;
    return take_front(lock);
  }

  /// Dequeue the oldest item if one is queued, without waiting.
  std::optional<T> try_pop() {
    std::unique_lock lock(mutex_);
    return take_front(lock);
  }

  /// Refuse further pushes and wake every waiting producer and consumer. Idempotent.
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    not_full_.notify_all();
    not_empty_.notify_all();
  }

  /// True once close() has been called.
  bool closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
  }

  /// Counters and current sizes.
  ChannelStats stats() const {
    std::lock_guard lock(mutex_);
    ChannelStats s = stats_;
    s.size = queue_.size();
    return s;
  }

  /// The most items the queue ever holds.
  std::size_t capacity() const { return capacity_; }
  /// The overflow policy.
  ChannelMode mode() const { return mode_; }

 private:
  std::optional<T> take_front(std::unique_lock<std::mutex>& lock) {
    if (queue_.empty()) return std::nullopt;
    std::optional<T> item(std::move(queue_.front()));
    queue_.pop_front();
    ++stats_.popped;
    lock.unlock();
    not_full_.notify_one();
    return item;
  }

  const std::size_t capacity_;
  const ChannelMode mode_;
  mutable std::mutex mutex_;
  std::condition_variable not_full_;
  std::condition_variable not_empty_;
  std::deque<T> queue_;
  bool closed_ = false;
  ChannelStats stats_;
};

}  // namespace silo::pipeline
