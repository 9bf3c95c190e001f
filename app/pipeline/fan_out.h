// FanOut<T>: one producer, several channels; every push() goes to each channel in turn.
//
// Use it when two consumer threads (the renderer and the HDF5 store) must both see the Frames:
//   movie mode: two Blocking channels -> both consumers receive every Frame, in order; the producer
//               waits for the slower of the two, memory stays bounded by the two capacities.
//   live mode:  a Latest channel for the renderer (newest frame wins) and a Blocking one for the store
//               (spacetime columns and exits must not be lost).
// Make T cheap to copy, e.g. std::shared_ptr<const Frame>: each channel gets a copy of the pointer,
// the Frame itself is shared read-only. (The alternative, one consumer thread that renders then stores,
// needs no FanOut at all: pop from one Blocking channel and do both in order.)
#pragma once
#include <cstddef>
#include <vector>

#include "app/pipeline/channel.h"

namespace silo::pipeline {

/// Broadcasts each item to a fixed list of channels (which the caller owns and outlives this).
template <class T>
class FanOut {
 public:
  /// Send to these channels, in this order.
  explicit FanOut(std::vector<Channel<T>*> channels) : channels_(std::move(channels)) {}

  /// Push a copy of the item into every channel; returns how many accepted it (closed ones refuse).
  std::size_t push(const T& item) {
    std::size_t accepted = 0;
    for (Channel<T>* channel : channels_) accepted += channel->push(item) ? 1 : 0;
    return accepted;
  }

  /// Close every channel (wakes every consumer).
  void close() {
    for (Channel<T>* channel : channels_) channel->close();
  }

  /// The channels, in push order.
  const std::vector<Channel<T>*>& channels() const { return channels_; }

 private:
  std::vector<Channel<T>*> channels_;
};

}  // namespace silo::pipeline
