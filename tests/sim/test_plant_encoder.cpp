// Incremental encoder model (quantisation, wrap, differenced velocity, index marks and latch) and the
// limit switches / index positions seen through DeltaRobot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "deltaplc/sim/plant/delta_robot.hpp"
#include "deltaplc/sim/plant/encoder.hpp"
#include "sampling.hpp"

namespace deltaplc::sim::plant {
namespace {

using Eigen::Vector3d;
constexpr double kDt = 125e-6;
constexpr double kN = 16.0;
constexpr std::int64_t kCpr = 131072;
constexpr double kDelta = 2.0 * testing::kPi / (kN * kCpr);  // rad of joint per count

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  return a / b - ((a % b != 0 && a < 0) ? 1 : 0);
}

TEST(Encoder, WrapToInt32) {
  EXPECT_EQ(wrap_to_int32(0), 0);
  EXPECT_EQ(wrap_to_int32(-5), -5);
  EXPECT_EQ(wrap_to_int32(2147483647LL), 2147483647);
  EXPECT_EQ(wrap_to_int32(2147483648LL), std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(wrap_to_int32(-2147483649LL), 2147483647);
  EXPECT_EQ(wrap_to_int32(4294967296LL + 7), 7);
}

TEST(Encoder, Resolution) {
  IncrementalEncoder e(EncoderParams{}, kN, 0.0);
  EXPECT_NEAR(e.resolution(), kDelta, 1e-22);
  EXPECT_NEAR(e.resolution(), 2.99605e-6, 1e-10);  // ≈ 3 µrad at the joint
}

// Every sampled count is ⌊q/Δ⌋ − ⌊q0/Δ⌋ + initial, i.e. the homed reading satisfies
// reading ≤ q < reading + Δ, and one motor revolution is exactly 131072 counts.
TEST(Encoder, Quantisation) {
  testing::Uniform u(81);
  for (int n = 0; n < 20; ++n) {
    const double q0 = u(-0.7, 1.7);
    EncoderParams ep;
    ep.initial_count = static_cast<std::int32_t>(u(-1e6, 1e6));
    IncrementalEncoder e(ep, kN, q0);
    EXPECT_EQ(e.count(), ep.initial_count);
    for (int k = 0; k < 50; ++k) {
      const double q = u(-0.75, 1.75);
      e.sample(q, kDt);
      const double reading = e.line_angle(e.homed_line());
      EXPECT_LE(reading, q + 1e-9 * kDelta);
      EXPECT_GT(reading + kDelta, q - 1e-9 * kDelta);
      // the count follows the homed line one for one
      EXPECT_EQ(static_cast<std::int64_t>(e.count()) - ep.initial_count, e.homed_line() - e.line(q0));
    }
  }
  // one motor revolution (2π/16 of joint angle) from the middle of a line: exactly cpr counts
  IncrementalEncoder e(EncoderParams{}, kN, 0.0);
  const double mid = (12345.5) * kDelta;
  e.sample(mid, kDt);
  const std::int32_t c0 = e.count();
  e.sample(mid + 2.0 * testing::kPi / kN, kDt);
  EXPECT_EQ(e.count() - c0, kCpr);
  // a sweep in steps of Δ/7: the count never skips and never goes back
  std::int32_t last = e.count();
  for (int k = 0; k < 2000; ++k) {
    e.sample(mid + 2.0 * testing::kPi / kN + k * kDelta / 7.0, kDt);
    EXPECT_GE(e.count(), last);
    EXPECT_LE(e.count() - last, 1);
    last = e.count();
  }
  EXPECT_NEAR(last - c0 - kCpr, 2000.0 / 7.0, 1.0);
}

// Count wrap: starting 1000 counts below INT32_MAX, moving up 3000 counts wraps to the negative
// end (two's complement, as the INTEGER32 object 0x6064); the differenced velocity is unaffected.
TEST(Encoder, CountWrapsAndVelocityIgnoresTheWrap) {
  EncoderParams ep;
  ep.initial_count = std::numeric_limits<std::int32_t>::max() - 1000;
  const double q0 = 0.5 * kDelta;  // mid-line
  IncrementalEncoder e(ep, kN, q0);
  const int per_step = 100;  // counts per sample
  bool wrapped = false;
  for (int k = 1; k <= 30; ++k) {
    e.sample(q0 + k * per_step * kDelta, kDt);
    const std::int64_t expect = static_cast<std::int64_t>(ep.initial_count) + k * per_step;
    EXPECT_EQ(e.count(), wrap_to_int32(expect));
    if (expect > std::numeric_limits<std::int32_t>::max()) {
      wrapped = true;
      EXPECT_LT(e.count(), 0);
    }
    EXPECT_EQ(e.velocity(), static_cast<std::int32_t>(std::lround(per_step / kDt)));  // 800000 counts/s
  }
  EXPECT_TRUE(wrapped);
  // and back down across the wrap
  for (int k = 29; k >= 0; --k) {
    e.sample(q0 + k * per_step * kDelta, kDt);
    EXPECT_EQ(e.count(), wrap_to_int32(static_cast<std::int64_t>(ep.initial_count) + k * per_step));
    EXPECT_EQ(e.velocity(), -800000);
  }
}

// Velocity = Δcount over the window / elapsed time, as a drive differences positions.
TEST(Encoder, VelocityByDifferencing) {
  for (int window : {1, 4, 16}) {
    EncoderParams ep;
    ep.velocity_window = window;
    IncrementalEncoder e(ep, kN, 0.0);
    std::vector<std::int32_t> counts{e.count()};
    testing::Uniform u(82);
    double q = 0.0;
    for (int k = 1; k <= 60; ++k) {
      q += u(-200, 400) * kDelta;  // −200 … 400 counts per sample
      e.sample(q, kDt);
      counts.push_back(e.count());
      const int w = std::min(k, window);
      const double expect = static_cast<double>(counts[k] - counts[k - w]) / (w * kDt);
      EXPECT_NEAR(e.velocity(), expect, 0.5 + 1e-9 * std::abs(expect)) << "window " << window << " k " << k;
    }
  }
  EXPECT_THROW(IncrementalEncoder(EncoderParams{131072, 0, -0.45, 2048, 17}, kN, 0.0), std::invalid_argument);
  EXPECT_THROW(IncrementalEncoder(EncoderParams{0, 0, -0.45, 2048, 1}, kN, 0.0), std::invalid_argument);
}

// Index marks: one per motor revolution at index_angle + k·2π/N; the signal is high for exactly
// index_width counts above each mark; crossing a mark in either direction latches the count of the
// mark itself.
TEST(Encoder, IndexMarksAndLatch) {
  EncoderParams ep;
  ep.initial_count = 777;
  const double q0 = -0.7;
  IncrementalEncoder e(ep, kN, q0);
  const std::int64_t mark0 = static_cast<std::int64_t>(std::floor(ep.index_angle / kDelta));
  const auto count_of_line = [&](std::int64_t line) {
    return wrap_to_int32(ep.initial_count + line - static_cast<std::int64_t>(std::floor(q0 / kDelta)));
  };
  // sweep up in steps of 37 counts over 5 motor revolutions
  std::vector<std::int32_t> latched;
  int high = 0;
  const double start = q0 + 0.5 * kDelta;
  for (std::int64_t k = 1; k * 37 < 5 * kCpr; ++k) {
    const double q = start + static_cast<double>(k * 37) * kDelta;
    e.sample(q, kDt);
    const std::int64_t line = static_cast<std::int64_t>(std::floor(q / kDelta));
    const std::int64_t phase = ((line - mark0) % kCpr + kCpr) % kCpr;
    EXPECT_EQ(e.index(), phase < ep.index_width) << "line " << line;
    high += e.index() ? 1 : 0;
    if (e.index_latched()) latched.push_back(e.index_latch_count());
  }
  // between 5 and 6 marks lie in ~5 revolutions from −0.7
  ASSERT_GE(latched.size(), 4u);
  for (std::size_t j = 0; j < latched.size(); ++j) {
    // the first mark above q0: mark0 + m·cpr
    const std::int64_t m =
        floor_div(static_cast<std::int64_t>(std::floor(q0 / kDelta)) - mark0, kCpr) + 1 + static_cast<std::int64_t>(j);
    EXPECT_EQ(latched[j], count_of_line(mark0 + m * kCpr));
  }
  EXPECT_NEAR(static_cast<double>(high) / latched.size(), ep.index_width / 37.0, 2.0);
  // back down: the same marks latch the same counts
  std::vector<std::int32_t> down;
  for (std::int64_t k = 5 * kCpr / 37; k >= 0; --k) {
    e.sample(start + static_cast<double>(k * 37) * kDelta, kDt);
    if (e.index_latched()) down.push_back(e.index_latch_count());
  }
  ASSERT_EQ(down.size(), latched.size());
  for (std::size_t j = 0; j < down.size(); ++j) EXPECT_EQ(down[j], latched[latched.size() - 1 - j]);
}

// The grating arithmetic (floor division by counts_per_rev; a shift for powers of two, the general
// integer division otherwise) against a brute-force model: random walks over many revolutions on
// both sides of the index mark and of zero, steps of up to 3 revolutions per sample, several gratings.
TEST(Encoder, IndexAndLatchMatchBruteForceForAnyGrating) {
  for (std::int32_t cpr : {131072, 100000, 12288, 4096, 7}) {
    EncoderParams ep;
    ep.counts_per_rev = cpr;
    ep.index_width = std::max(1, cpr / 64);
    ep.initial_count = -5;
    const double delta = 2.0 * testing::kPi / (kN * cpr);
    const double q0 = -0.31;
    IncrementalEncoder e(ep, kN, q0);
    const std::int64_t idx = e.line(ep.index_angle), line0 = e.line(q0);
    const auto floor_div_bf = [](std::int64_t a, std::int64_t b) {
      return static_cast<std::int64_t>(std::floor(static_cast<double>(a) / static_cast<double>(b)));
    };
    testing::Uniform u(cpr);
    std::int64_t prev = line0;
    int latches = 0;
    for (int k = 0; k < 4000; ++k) {
      const double q = std::clamp(e.line_angle(prev) + u(-3.0, 3.0) * cpr * delta + 0.5 * delta, -1.5, 1.5);
      e.sample(q, kDt);
      const std::int64_t line = e.line(q);
      ASSERT_EQ(e.count(), wrap_to_int32(ep.initial_count + line - line0));
      const std::int64_t phase = line - idx - floor_div_bf(line - idx, cpr) * cpr;
      ASSERT_EQ(e.index(), phase < ep.index_width) << "cpr " << cpr << " line " << line;
      const std::int64_t lo = std::min(prev, line), hi = std::max(prev, line);
      bool crossed = false;
      std::int64_t mark = 0;
      for (std::int64_t j = floor_div_bf(lo - idx, cpr) - 1; j <= floor_div_bf(hi - idx, cpr) + 1; ++j) {
        const std::int64_t m = idx + j * cpr;
        if (m > lo && m <= hi && (!crossed || (line > prev ? m > mark : m < mark))) {
          crossed = true;
          mark = m;
        }
      }
      ASSERT_EQ(e.index_latched(), crossed) << "cpr " << cpr << " " << prev << " -> " << line;
      if (crossed) {
        ASSERT_EQ(e.index_latch_count(), wrap_to_int32(ep.initial_count + mark - line0));
        ++latches;
      }
      prev = line;
    }
    EXPECT_GT(latches, 500) << cpr;  // the walk does cross marks, in both directions
  }
}

TEST(Encoder, JumpOffsetsTheCountAndStays) {
  IncrementalEncoder a(EncoderParams{}, kN, 0.2), b(EncoderParams{}, kN, 0.2);
  b.add_jump(5000);
  for (int k = 1; k <= 10; ++k) {
    a.sample(0.2 + k * 1e-4, kDt);
    b.sample(0.2 + k * 1e-4, kDt);
    EXPECT_EQ(b.count() - a.count(), 5000);
  }
  EXPECT_EQ(a.velocity(), b.velocity());
}

// Through the robot: every axis swept up over its whole range at 0.3 rad/s (no gravity, a test-local
// velocity loop on the true velocity), then down again. The negative switch goes off where θ
// crosses −0.65 rad, the positive one comes on at +1.65 rad, each index latch is the count of a
// mark at index_angle + k·2π/16, identical in both directions.
TEST(PlantSwitches, LimitSwitchAndIndexPositions) {
  RobotPlantParams p = plant_params(ParameterSet::robot, true);
  p.robot.gravity = 0.0;
  const JointLimits& l = p.axes[0].limits;
  const double lo = l.lower_stop + 0.02, hi = l.upper_stop - 0.02;
  DeltaRobot r(p, Vector3d::Constant(lo));
  const double res = r.encoder(0).resolution();
  std::array<std::vector<std::int32_t>, 3> up, down;
  std::array<int, 3> neg_off = {0, 0, 0}, pos_on = {0, 0, 0};
  const auto sweep = [&](double v_ref, double until, std::array<std::vector<std::int32_t>, 3>& latches) {
    for (int k = 0; k < 200000; ++k) {
      const RobotState before = r.state();
      std::array<AxisSensors, 3> prev = r.sensors();
      if ((v_ref > 0 && before.q.minCoeff() >= until) || (v_ref < 0 && before.q.maxCoeff() <= until)) return true;
      const Vector3d tau = 20.0 * (Vector3d::Constant(v_ref) - before.qd);
      if (r.step(tau, kDt) != StepStatus::ok) return false;
      for (int i = 0; i < 3; ++i) {
        const double qa = before.q(i), qb = r.state().q(i);
        const AxisSensors& s = r.sensors(i);
        if (s.negative_limit != prev[i].negative_limit) {  // toggled: the switch point lies in [qa, qb]
          EXPECT_LE(std::min(qa, qb), l.negative_switch);
          EXPECT_GE(std::max(qa, qb), l.negative_switch);
          if (!s.negative_limit) ++neg_off[i];
        }
        if (s.positive_limit != prev[i].positive_limit) {
          EXPECT_LE(std::min(qa, qb), l.positive_switch);
          EXPECT_GE(std::max(qa, qb), l.positive_switch);
          if (s.positive_limit) ++pos_on[i];
        }
        EXPECT_EQ(s.negative_limit, qb <= l.negative_switch);
        EXPECT_EQ(s.positive_limit, qb >= l.positive_switch);
        if (s.index_latched) {
          latches[i].push_back(s.index_latch_count);
          // the mark's angle: (latched count − count now)·Δ + θ now, within a count
          const double mark = qb + (s.index_latch_count - s.position_counts) * res;
          const double k_mark = (mark - p.axes[i].encoder.index_angle) / (2.0 * testing::kPi / 16.0);
          EXPECT_NEAR(k_mark, std::round(k_mark), 2.0 * res / (2.0 * testing::kPi / 16.0));
          EXPECT_LE(std::min(qa, qb) - res, mark);
          EXPECT_GE(std::max(qa, qb) + res, mark);
        }
      }
    }
    return false;
  };
  EXPECT_TRUE(r.sensors(0).negative_limit);
  ASSERT_TRUE(sweep(0.3, hi, up));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(neg_off[i], 1);
    EXPECT_EQ(pos_on[i], 1);
    EXPECT_TRUE(r.sensors(i).positive_limit);
    // marks in (lo, hi): −0.45 + k·π/8 for k = 0 … 5
    EXPECT_EQ(up[i].size(), 6u) << "axis " << i;
  }
  ASSERT_TRUE(sweep(-0.3, lo, down));
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(down[i].size(), up[i].size());
    for (std::size_t j = 0; j < up[i].size(); ++j) EXPECT_EQ(down[i][j], up[i][up[i].size() - 1 - j]);
    EXPECT_TRUE(r.sensors(i).negative_limit);
  }
}

}  // namespace
}  // namespace deltaplc::sim::plant
