// deltaplc-runtime: PlantIo — the plant's PDOs copied to and from the process image.
#include "deltaplc/runtime/plant_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace deltaplc::runtime {

namespace {

template <class T>
void put(std::uint8_t* area, std::size_t size, std::size_t offset, T value) {
  if (offset + sizeof(T) > size) return;
  std::memcpy(area + offset, &value, sizeof(T));  // little-endian host, as the image
}

template <class T>
T get(const std::uint8_t* area, std::size_t size, std::size_t offset) {
  T v{};
  if (offset + sizeof(T) <= size) std::memcpy(&v, area + offset, sizeof(T));
  return v;
}

}  // namespace

PlantIo::PlantIo(const sim::plant::PlantConfig& config) : plant_(config) {}

void PlantIo::read_inputs(IoImage& image) {
  std::uint8_t* in = image.data(IoArea::Input);
  const std::size_t n = image.size(IoArea::Input);
  for (int i = 0; i < 3; ++i) {
    const sim::plant::TxPdo& tx = plant_.txpdo(i);
    const std::size_t b = kInputBlock * static_cast<std::size_t>(i);
    put<std::uint16_t>(in, n, b + 0, tx.statusword);                  // 0x6041
    put<std::int8_t>(in, n, b + 2, tx.modes_of_operation_display);    // 0x6061
    put<std::int32_t>(in, n, b + 4, tx.position_actual_value);        // 0x6064
    put<std::int32_t>(in, n, b + 8, tx.velocity_actual_value);        // 0x606C
    put<std::int16_t>(in, n, b + 12, tx.torque_actual_value);         // 0x6077
    put<std::uint16_t>(in, n, b + 14, tx.error_code);                 // 0x603F
    put<std::uint32_t>(in, n, b + 16, tx.digital_inputs);             // 0x60FD
    put<std::uint16_t>(in, n, b + 20, tx.touch_probe_status);         // 0x60B9
    put<std::int32_t>(in, n, b + 24, tx.touch_probe_pos1_pos_value);  // 0x60BA
  }
  if (kEStopByte < n) {
    if (estop_pressed_) in[kEStopByte] &= static_cast<std::uint8_t>(~1u);
    else in[kEStopByte] |= 1u;
  }
}

void PlantIo::write_outputs(const IoImage& image) {
  const std::uint8_t* out = image.data(IoArea::Output);
  const std::size_t n = image.size(IoArea::Output);
  for (int i = 0; i < 3; ++i) {
    sim::plant::RxPdo& rx = plant_.rxpdo(i);
    const std::size_t b = kOutputBlock * static_cast<std::size_t>(i);
    rx.controlword = get<std::uint16_t>(out, n, b + 0);          // 0x6040
    rx.modes_of_operation = get<std::int8_t>(out, n, b + 2);     // 0x6060
    rx.target_torque = get<std::int16_t>(out, n, b + 4);         // 0x6071
    rx.touch_probe_function = get<std::uint16_t>(out, n, b + 6); // 0x60B8
  }
  last_out_.fill(0);
  std::memcpy(last_out_.data(), out, std::min(n, last_out_.size()));
  ++writes_;
}

std::uint16_t PlantIo::controlword(int axis) const noexcept {
  return get<std::uint16_t>(last_out_.data(), last_out_.size(), kOutputBlock * static_cast<std::size_t>(axis));
}

std::int16_t PlantIo::target_torque(int axis) const noexcept {
  return get<std::int16_t>(last_out_.data(), last_out_.size(), kOutputBlock * static_cast<std::size_t>(axis) + 4);
}

void PlantIo::advance(std::int64_t ns) {
  carry_ns_ += ns;
  while (carry_ns_ >= kDriveCycleNs) {
    carry_ns_ -= kDriveCycleNs;
    if (plant_.step() != sim::plant::StepStatus::ok) ++failed_steps_;
    ++steps_;
    const Eigen::Vector3d& tau = plant_.state().motor_torque;
    const double m = tau.cwiseAbs().maxCoeff();
    if (m > peak_torque_ || !std::isfinite(m)) peak_torque_ = std::isfinite(m) ? m : peak_torque_;
  }
}

}  // namespace deltaplc::runtime
