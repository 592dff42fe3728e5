// The LCM bridge's single-producer / single-consumer ring (runtime/lcm_bridge/spsc_ring.hpp): order,
// drop-and-count when full (never blocks), and no loss or reordering between two threads.
#include "spsc_ring.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <thread>

namespace {

using deltaplc::runtime::lcm_bridge::SpscRing;

struct Item {
  std::uint64_t n;
  double payload[6];
};

TEST(SpscRing, FifoAndDropWhenFull) {
  SpscRing<Item, 8> ring;
  Item out{};
  EXPECT_FALSE(ring.pop(out));
  for (std::uint64_t i = 0; i < 8; ++i) EXPECT_TRUE(ring.push({i, {}}));
  EXPECT_FALSE(ring.push({99, {}}));  // full: dropped, counted
  EXPECT_FALSE(ring.push({100, {}}));
  EXPECT_EQ(ring.dropped(), 2u);
  for (std::uint64_t i = 0; i < 8; ++i) {
    ASSERT_TRUE(ring.pop(out));
    EXPECT_EQ(out.n, i);
  }
  EXPECT_FALSE(ring.pop(out));
  EXPECT_TRUE(ring.push({8, {}}));  // wraps around
  ASSERT_TRUE(ring.pop(out));
  EXPECT_EQ(out.n, 8u);
}

TEST(SpscRing, TwoThreadsEveryPushedItemArrivesInOrder) {
  SpscRing<Item, 64> ring;
  constexpr std::uint64_t kN = 200000;
  std::atomic<bool> done{false};
  std::uint64_t pushed = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kN; ++i) {
      Item it{i, {}};
      for (double& p : it.payload) p = static_cast<double>(i);
      if (ring.push(it)) ++pushed;
    }
    done = true;
  });
  std::uint64_t received = 0, last = 0;
  bool first = true, torn = false, order = true;
  Item out{};
  const auto take = [&] {
    for (double p : out.payload) torn = torn || p != static_cast<double>(out.n);
    order = order && (first || out.n > last);
    first = false;
    last = out.n;
    ++received;
  };
  for (;;) {
    if (ring.pop(out)) {
      take();
    } else if (done.load()) {  // the producer has finished: whatever is left, then stop
      while (ring.pop(out)) take();
      break;
    }
  }
  producer.join();
  EXPECT_FALSE(torn);
  EXPECT_TRUE(order);
  EXPECT_EQ(received, pushed);
  EXPECT_EQ(pushed + ring.dropped(), kN);
}

}  // namespace
