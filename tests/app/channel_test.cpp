// Channel<T>: ordering, loss, bounds, close semantics. No test depends on timing:
// "slow" consumers and "blocked" producers are forced by waiting on the channel's own counters.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "app/pipeline/channel.h"

namespace silo::pipeline {
namespace {

// Counts how many owning instances exist at once, to show that memory stays bounded.
struct Tracked {
  static inline std::atomic<int> alive{0};
  static inline std::atomic<int> max_alive{0};
  int value = -1;
  bool owns = false;

  explicit Tracked(int v) : value(v), owns(true) { grab(); }
  Tracked(const Tracked& o) : value(o.value), owns(o.owns) {
    if (owns) grab();
  }
  Tracked(Tracked&& o) noexcept : value(o.value), owns(o.owns) { o.owns = false; }
  Tracked& operator=(const Tracked&) = delete;
  Tracked& operator=(Tracked&&) = delete;
  ~Tracked() {
    if (owns) alive.fetch_sub(1);
  }
  static void grab() {
    const int now = alive.fetch_add(1) + 1;
    int seen = max_alive.load();
    while (now > seen && !max_alive.compare_exchange_weak(seen, now)) {
    }
  }
};

// Spin (yielding) until the predicate on the channel's counters holds.
template <class T, class Pred>
void wait_until(const Channel<T>& channel, Pred pred) {
  while (!pred(channel.stats())) std::this_thread::yield();
}

TEST(Channel, RejectsZeroCapacity) {
  EXPECT_THROW(Channel<int>(0, ChannelMode::Blocking), std::invalid_argument);
}

// Blocking mode with the slowest possible consumer: it pops only when the queue is full.
// Expected: every item arrives, in push order; the queue reaches but never exceeds its capacity;
// at most capacity + 2 items exist at once (queue + one in the producer's hand + one being consumed).
TEST(Channel, BlockingSlowConsumerKeepsOrderLosesNothingAndStaysBounded) {
  constexpr int kItems = 2000;
  constexpr std::size_t kCapacity = 4;
  Tracked::alive = 0;
  Tracked::max_alive = 0;
  Channel<Tracked> channel(kCapacity, ChannelMode::Blocking);
  std::atomic<bool> producer_done{false};

  std::thread producer([&] {
    for (int i = 0; i < kItems; ++i) ASSERT_TRUE(channel.push(Tracked(i)));
    producer_done = true;
    channel.close();
  });

  std::vector<int> received;
  for (;;) {
    wait_until(channel, [&](const ChannelStats& s) { return s.size == kCapacity || producer_done; });
    std::optional<Tracked> item = channel.pop();
    if (!item) break;
    received.push_back(item->value);
  }
  producer.join();

  ASSERT_EQ(received.size(), static_cast<std::size_t>(kItems));
  for (int i = 0; i < kItems; ++i) ASSERT_EQ(received[i], i) << "out of order at " << i;
  const ChannelStats s = channel.stats();
  EXPECT_EQ(s.pushed, static_cast<std::uint64_t>(kItems));
  EXPECT_EQ(s.popped, static_cast<std::uint64_t>(kItems));
  EXPECT_EQ(s.dropped, 0u);
  EXPECT_EQ(s.max_size, kCapacity);  // the consumer waited for a full queue, so it was reached
  EXPECT_LE(Tracked::max_alive.load(), static_cast<int>(kCapacity) + 2);
  EXPECT_EQ(Tracked::alive.load(), 0);
}

// A push into a full Blocking channel waits until a pop makes room, then lands at the back.
TEST(Channel, BlockingPushWaitsForRoom) {
  Channel<int> channel(2, ChannelMode::Blocking);
  ASSERT_TRUE(channel.push(0));
  ASSERT_TRUE(channel.push(1));
  std::thread producer([&] { EXPECT_TRUE(channel.push(2)); });
  wait_until(channel, [](const ChannelStats& s) { return s.waiting_producers == 1; });
  // The producer is parked: the third item is not in yet.
  EXPECT_EQ(channel.stats().pushed, 2u);
  EXPECT_EQ(channel.stats().size, 2u);
  EXPECT_EQ(channel.pop(), 0);
  producer.join();
  EXPECT_EQ(channel.stats().blocked_pushes, 1u);
  EXPECT_EQ(channel.pop(), 1);
  EXPECT_EQ(channel.pop(), 2);
  EXPECT_EQ(channel.stats().max_size, 2u);
}

// Latest mode with no consumer at all: 100 pushes into capacity 3 must all return (a blocking push
// would hang this single-threaded test), 97 oldest are dropped and the 3 newest remain, in order.
TEST(Channel, LatestNeverBlocksAndKeepsTheNewest) {
  Channel<int> channel(3, ChannelMode::Latest);
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(channel.push(i));
  const ChannelStats s = channel.stats();
  EXPECT_EQ(s.pushed, 100u);
  EXPECT_EQ(s.dropped, 97u);
  EXPECT_EQ(s.blocked_pushes, 0u);
  EXPECT_EQ(s.max_size, 3u);
  EXPECT_EQ(channel.try_pop(), 97);
  EXPECT_EQ(channel.try_pop(), 98);
  EXPECT_EQ(channel.try_pop(), 99);
  EXPECT_EQ(channel.try_pop(), std::nullopt);
}

// Latest mode with a concurrent consumer (live mode, capacity 1). Whatever the interleaving:
// the consumer sees strictly increasing items, pushed = popped + dropped, and it always gets the
// very last item (only an older item is ever dropped, and nothing is pushed after the last one).
TEST(Channel, LatestConcurrentConsumerSeesIncreasingItemsAndTheLastOne) {
  constexpr int kItems = 20000;
  Channel<int> channel(1, ChannelMode::Latest);
  std::thread producer([&] {
    for (int i = 0; i < kItems; ++i) channel.push(i);
    channel.close();
  });
  int last = -1;
  std::uint64_t count = 0;
  while (std::optional<int> item = channel.pop()) {
    ASSERT_GT(*item, last);
    last = *item;
    ++count;
  }
  producer.join();
  const ChannelStats s = channel.stats();
  EXPECT_EQ(last, kItems - 1);
  EXPECT_EQ(s.blocked_pushes, 0u);
  EXPECT_EQ(s.popped, count);
  EXPECT_EQ(s.pushed, s.popped + s.dropped);
  EXPECT_EQ(s.pushed, static_cast<std::uint64_t>(kItems));
  EXPECT_LE(s.max_size, 1u);
}

// close() wakes a consumer blocked on an empty channel, which then gets nullopt.
TEST(Channel, CloseWakesBlockedConsumer) {
  Channel<int> channel(2, ChannelMode::Blocking);
  std::optional<int> got = 42;
  std::thread consumer([&] { got = channel.pop(); });
  wait_until(channel, [](const ChannelStats& s) { return s.waiting_consumers == 1; });
  channel.close();
  consumer.join();
  EXPECT_EQ(got, std::nullopt);
}

// close() wakes a producer blocked on a full channel; its push fails and its item is not queued.
TEST(Channel, CloseWakesBlockedProducer) {
  Channel<int> channel(1, ChannelMode::Blocking);
  ASSERT_TRUE(channel.push(7));
  bool accepted = true;
  std::thread producer([&] { accepted = channel.push(8); });
  wait_until(channel, [](const ChannelStats& s) { return s.waiting_producers == 1; });
  channel.close();
  producer.join();
  EXPECT_FALSE(accepted);
  EXPECT_EQ(channel.stats().rejected, 1u);
  EXPECT_EQ(channel.pop(), 7);  // queued before close: still delivered
  EXPECT_EQ(channel.pop(), std::nullopt);
}

// After close(): pushes are refused, queued items drain in order, then pop() returns nullopt forever.
TEST(Channel, ClosedChannelDrainsThenReturnsNullopt) {
  for (ChannelMode mode : {ChannelMode::Blocking, ChannelMode::Latest}) {
    Channel<std::unique_ptr<int>> channel(4, mode);  // move-only items work
    ASSERT_TRUE(channel.push(std::make_unique<int>(1)));
    ASSERT_TRUE(channel.push(std::make_unique<int>(2)));
    channel.close();
    channel.close();  // idempotent
    EXPECT_TRUE(channel.closed());
    EXPECT_FALSE(channel.push(std::make_unique<int>(3)));
    auto a = channel.pop();
    auto b = channel.pop();
    ASSERT_TRUE(a && b);
    EXPECT_EQ(**a, 1);
    EXPECT_EQ(**b, 2);
    EXPECT_EQ(channel.pop(), std::nullopt);
    EXPECT_EQ(channel.pop(), std::nullopt);
    EXPECT_EQ(channel.stats().rejected, 1u);
  }
}

// Two producers, two consumers, Blocking: the multiset of received items is exactly what was sent
// (sum 0 + 1 + ... + (n-1) = n(n-1)/2 over both producers' disjoint ranges), and per producer the order holds.
TEST(Channel, BlockingManyToManyLosesNothing) {
  constexpr int kPerProducer = 3000;
  Channel<int> channel(3, ChannelMode::Blocking);
  std::thread p0([&] {
    for (int i = 0; i < kPerProducer; ++i) channel.push(i);
  });
  std::thread p1([&] {
    for (int i = 0; i < kPerProducer; ++i) channel.push(kPerProducer + i);
  });
  std::vector<int> got0, got1;
  std::thread c0([&] {
    while (auto v = channel.pop()) got0.push_back(*v);
  });
  std::thread c1([&] {
    while (auto v = channel.pop()) got1.push_back(*v);
  });
  p0.join();
  p1.join();
  channel.close();
  c0.join();
  c1.join();
  long long sum = 0;
  for (int v : got0) sum += v;
  for (int v : got1) sum += v;
  const long long n = 2LL * kPerProducer;
  EXPECT_EQ(got0.size() + got1.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(sum, n * (n - 1) / 2);
  // Within one consumer, items from the same producer appear in increasing order.
  for (const auto* got : {&got0, &got1}) {
    int last_low = -1, last_high = -1;
    for (int v : *got) {
      int& last = v < kPerProducer ? last_low : last_high;
      EXPECT_GT(v, last);
      last = v;
    }
  }
  EXPECT_LE(channel.stats().max_size, 3u);
}

}  // namespace
}  // namespace silo::pipeline
