#include "deltaplc/sim/plant/encoder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace deltaplc::sim::plant {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;

/// ⌊a / b⌋ for b > 0.
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

}  // namespace

std::int32_t wrap_to_int32(std::int64_t v) {
  const auto u = static_cast<std::uint32_t>(static_cast<std::uint64_t>(v));  // modulo 2^32
  if (u <= static_cast<std::uint32_t>(std::numeric_limits<std::int32_t>::max()))
    return static_cast<std::int32_t>(u);
  return static_cast<std::int32_t>(u - 2147483648u) + std::numeric_limits<std::int32_t>::min();
}

IncrementalEncoder::IncrementalEncoder(const EncoderParams& p, double gear_ratio, double q0) : p_(p) {
  if (p.counts_per_rev <= 0) throw std::invalid_argument("encoder: counts_per_rev must be positive");
  if (p.index_width < 1 || p.index_width > p.counts_per_rev)
    throw std::invalid_argument("encoder: index_width must be in [1, counts_per_rev]");
  if (p.velocity_window < 1 || p.velocity_window > kMaxVelocityWindow)
    throw std::invalid_argument("encoder: velocity_window must be in [1, 16]");
  if (!(gear_ratio > 0.0) || !std::isfinite(gear_ratio))
    throw std::invalid_argument("encoder: gear ratio must be positive");
  if (!std::isfinite(q0) || !std::isfinite(p.index_angle))
    throw std::invalid_argument("encoder: non-finite angle");
  lines_per_rad_ = gear_ratio * static_cast<double>(p.counts_per_rev) / kTwoPi;
  resolution_ = 1.0 / lines_per_rad_;
  line0_ = line(q0);
  index_line_ = line(p.index_angle);
  line_ = line0_;
  count_ = p.initial_count;
  history_.fill(p.initial_count);
  history_dt_.fill(0.0);
  for (int k = 0; k < 31; ++k)
    if (p.counts_per_rev == (std::int32_t{1} << k)) cpr_shift_ = k;
  index_ = index_level(line_);
}

std::int64_t IncrementalEncoder::line(double q) const {
  const double x = q * lines_per_rad_;  // |x| < 2^53 for any joint angle the plant can reach
  const auto i = static_cast<std::int64_t>(x);  // truncation toward zero …
  return (x < static_cast<double>(i)) ? i - 1 : i;  // … made ⌊x⌋
}

std::int32_t IncrementalEncoder::reading(std::int64_t l) const {
  return wrap_to_int32(static_cast<std::int64_t>(p_.initial_count) + (l - line0_) + jump_);
}

void IncrementalEncoder::add_jump(std::int32_t counts) {
  jump_ += counts;
  count_ = reading(line_);
}

std::int64_t IncrementalEncoder::floor_div_cpr(std::int64_t a) const {
  // a power-of-two grating (the default 2^17): an arithmetic shift is ⌊a / 2^k⌋ (C++20 semantics,
  // which GCC/Clang implement in every mode)
  return cpr_shift_ >= 0 ? (a >> cpr_shift_) : floor_div(a, p_.counts_per_rev);
}

bool IncrementalEncoder::index_level(std::int64_t l) const {
  const std::int64_t m = l - index_line_;
  return (m - floor_div_cpr(m) * p_.counts_per_rev) < p_.index_width;
}

void IncrementalEncoder::sample(double q, double dt) {
  const std::int64_t cpr = p_.counts_per_rev;
  const std::int64_t prev = line_;
  if (std::isfinite(q)) line_ = line(q);
  count_ = reading(line_);
  index_ = index_level(line_);

  // index marks crossed since the previous sample: marks in (min, max] of the two lines
  latched_ = false;
  if (line_ != prev) {
    const std::int64_t lo = std::min(prev, line_), hi = std::max(prev, line_);
    const std::int64_t first = index_line_ + (floor_div_cpr(lo - index_line_) + 1) * cpr;
    if (first <= hi) {
      const std::int64_t last = index_line_ + floor_div_cpr(hi - index_line_) * cpr;
      latched_ = true;
      latch_count_ = reading(line_ > prev ? last : first);  // the last mark passed
    }
  }

  constexpr int kRing = kMaxVelocityWindow + 1;
  head_ = head_ + 1 == kRing ? 0 : head_ + 1;
  history_[head_] = count_;
  history_dt_[head_] = dt;
  filled_ = std::min(filled_ + 1, p_.velocity_window);
  double elapsed = 0.0;
  for (int k = 0, j = head_; k < filled_; ++k, j = j == 0 ? kRing - 1 : j - 1) elapsed += history_dt_[j];
  const int oldest = head_ - filled_ < 0 ? head_ - filled_ + kRing : head_ - filled_;
  const std::int32_t old = history_[oldest];
  const std::int32_t delta = wrap_to_int32(static_cast<std::int64_t>(count_) - old);
  if (elapsed > 0.0) {  // rounded to the nearest count/s (halves away from zero)
    const double v = std::clamp(static_cast<double>(delta) / elapsed, -2147483648.0, 2147483647.0);
    velocity_ = static_cast<std::int32_t>(v + (v >= 0.0 ? 0.5 : -0.5));
  } else {
    velocity_ = 0;
  }
}

}  // namespace deltaplc::sim::plant
