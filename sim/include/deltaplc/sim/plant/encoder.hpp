// deltaplc::sim::plant — incremental motor-shaft encoder with index marks, sampled by the drive.
//
// Model. The motor shaft turns N·θ (θ the joint angle, N the gear ratio). The grating has
// counts_per_rev lines per motor turn; the "line" of a joint angle is ⌊N·θ·cpr / 2π⌋ (so line
// boundaries sit at multiples of Δ = 2π/(N·cpr) ≈ 3.0 µrad of joint angle). The counter is
// incremental: it reports initial_count at power-on and then counts lines crossed, plus any jump
// injected by a test, in 32-bit two's complement arithmetic (it wraps from 2³¹−1 to −2³¹, as the
// INTEGER32 object 0x6064 does). Velocity is the difference of the counts over the last
// velocity_window samples divided by the elapsed time (counts/s), computed modulo 2³², so a wrap does
// not disturb it. Index marks sit at index_angle + k·2π/N; the index signal is high for index_width
// counts above each mark, and every crossing of a mark between two samples (either direction) latches
// the count of the mark itself, as a drive's hardware capture (touch probe) does.
#pragma once

#include <array>
#include <cstdint>

#include "deltaplc/sim/plant/params.hpp"

namespace deltaplc::sim::plant {

/// Wrap a 64-bit count to the INTEGER32 range (two's complement, well-defined on every compiler).
[[nodiscard]] std::int32_t wrap_to_int32(std::int64_t v);

class IncrementalEncoder {
 public:
  static constexpr int kMaxVelocityWindow = 16;

  IncrementalEncoder() = default;
  /// Powered on with the joint at q0 (rad). Throws std::invalid_argument on bad parameters.
  IncrementalEncoder(const EncoderParams& p, double gear_ratio, double q0);

  /// Absolute line index of joint angle q (the physical grating, independent of power-on).
  [[nodiscard]] std::int64_t line(double q) const;
  /// Joint angle of the lower edge of a line (rad).
  [[nodiscard]] double line_angle(std::int64_t line) const { return static_cast<double>(line) * resolution_; }

  /// One drive sample at joint angle q, dt (s) after the previous one.
  void sample(double q, double dt);

  [[nodiscard]] std::int32_t count() const { return count_; }                  ///< counts
  [[nodiscard]] std::int32_t velocity() const { return velocity_; }            ///< counts/s
  [[nodiscard]] bool index() const { return index_; }                          ///< signal level
  [[nodiscard]] bool index_latched() const { return latched_; }                ///< a mark was crossed in the last sample
  [[nodiscard]] std::int32_t index_latch_count() const { return latch_count_; }  ///< count of that mark
  /// The line the counter currently believes it is on (physical line + injected jumps): the
  /// quantised joint angle a perfectly homed drive reads is line_angle(homed_line()).
  [[nodiscard]] std::int64_t homed_line() const { return line_ + jump_; }
  /// Joint radians per count, Δ = 2π/(N·cpr).
  [[nodiscard]] double resolution() const { return resolution_; }
  [[nodiscard]] const EncoderParams& params() const { return p_; }

  /// Fault injection: the counter jumps by `counts` (and stays offset, like lost pulses).
  void add_jump(std::int32_t counts);

 private:
  [[nodiscard]] std::int32_t reading(std::int64_t line) const;
  [[nodiscard]] std::int64_t floor_div_cpr(std::int64_t a) const;  ///< ⌊a / counts_per_rev⌋
  [[nodiscard]] bool index_level(std::int64_t line) const;          ///< index signal at a line

  EncoderParams p_{};
  double lines_per_rad_ = 0.0;  // N·cpr/2π
  double resolution_ = 0.0;     // 1 / lines_per_rad_
  int cpr_shift_ = -1;          // log2(counts_per_rev) if it is a power of two, else −1
  std::int64_t line0_ = 0;      // line at power-on
  std::int64_t index_line_ = 0; // line of one index mark
  std::int64_t line_ = 0;       // line at the last sample
  std::int64_t jump_ = 0;       // injected offset (counts)
  std::int32_t count_ = 0;
  std::int32_t velocity_ = 0;
  bool index_ = false;
  bool latched_ = false;
  std::int32_t latch_count_ = 0;
  // the last velocity_window + 1 counts and the dt of each sample (ring buffers)
  std::array<std::int32_t, kMaxVelocityWindow + 1> history_{};
  std::array<double, kMaxVelocityWindow + 1> history_dt_{};
  int head_ = 0;      // index of the newest entry
  int filled_ = 0;    // samples taken so far (saturates at the window)
};

}  // namespace deltaplc::sim::plant
