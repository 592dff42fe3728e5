// deltaplc-runtime: the simulated Delta robot (sim/…/plant) as the runtime's I/O driver and
// simulated plant. The process image follows plc/README.md ("I/O address map"):
//   inputs  drive i (0-based) TxPDO at byte 32·i, e-stop circuit closed at %IX96.0,
//   outputs drive i RxPDO at byte 16·i.
// advance(ns) steps the plant in whole 125 µs drive cycles (a remainder is carried over), so one
// 1 ms I/O cycle is 8 drive cycles. The runtime calls it between cycles on the simulated clock and
// from the I/O task before read_inputs on the real-time clock; one caller at a time.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>

#include "deltaplc/runtime/io.hpp"
#include "deltaplc/sim/plant/plant.hpp"

namespace deltaplc::runtime {

class PlantIo final : public IoDriver, public SimulatedPlant {
 public:
  static constexpr std::size_t kInputBlock = 32;   // bytes of one drive's TxPDO block
  static constexpr std::size_t kOutputBlock = 16;  // bytes of one drive's RxPDO block
  static constexpr std::size_t kEStopByte = 96;    // %IX96.0
  static constexpr std::size_t kInputBytes = 97;
  static constexpr std::size_t kOutputBytes = 48;
  static constexpr std::int64_t kDriveCycleNs = 125'000;

  explicit PlantIo(const sim::plant::PlantConfig& config = sim::plant::PlantConfig{});

  void read_inputs(IoImage& image) override;
  void write_outputs(const IoImage& image) override;
  void advance(std::int64_t ns) override;

  // The e-stop circuit: open (pressed) reads %IX96.0 = FALSE from the next read_inputs on.
  void set_estop_pressed(bool pressed) noexcept { estop_pressed_ = pressed; }
  bool estop_pressed() const noexcept { return estop_pressed_; }

  sim::plant::Plant& plant() noexcept { return plant_; }
  const sim::plant::Plant& plant() const noexcept { return plant_; }

  // The output bytes of the last write_outputs (what the drives were sent), and how many writes.
  const std::array<std::uint8_t, kOutputBytes>& last_outputs() const noexcept { return last_out_; }
  std::uint64_t output_writes() const noexcept { return writes_; }
  // Decoded from last_outputs(): controlword and target torque (‰) of drive i (0-based).
  std::uint16_t controlword(int axis) const noexcept;
  std::int16_t target_torque(int axis) const noexcept;

  // Measured over the drive cycles since construction (or reset_peaks): the largest |torque| a
  // motor applied at its joint (N·m, the plant's truth), and drive cycles whose dynamics failed.
  double peak_joint_torque() const noexcept { return peak_torque_; }
  std::uint64_t failed_steps() const noexcept { return failed_steps_; }
  std::uint64_t drive_cycles() const noexcept { return steps_; }
  void reset_peaks() noexcept { peak_torque_ = 0.0; }

 private:
  sim::plant::Plant plant_;
  bool estop_pressed_ = false;
  std::int64_t carry_ns_ = 0;
  std::array<std::uint8_t, kOutputBytes> last_out_{};
  std::uint64_t writes_ = 0;
  double peak_torque_ = 0.0;
  std::uint64_t failed_steps_ = 0;
  std::uint64_t steps_ = 0;
};

}  // namespace deltaplc::runtime
