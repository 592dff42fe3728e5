// deltaplc-runtime: the CANopen bus as the runtime's I/O driver. It maps the three CiA 402 drives
// on the bus to the process image exactly as PlantIo maps the in-process plant (plc/README.md,
// "I/O address map": drive i's inputs at byte 32·i, outputs at 16·i, %IX96.0 e-stop circuit), so
// plc/'s FB_Cia402Drive cannot tell the two apart. Values pass unchanged: the bus carries the
// drive's own units (counts, counts/s, ‰ of rated torque) and the PLC converts them once
// (ST_AxisScaling), after the master checked at start-up that the drive's 0x608F/0x6091/0x6076
// are what that scaling assumes.
//
// A node with a communication fault (heartbeat lost, sync TPDOs missing, PDO length error, frames
// lost, interface down, start-up refused) reads as a drive in Fault (statusword 0x0008) with the
// EMCY code as 0x603F error code: the PLC's supervision takes its GroupErrorStop and quick-stops the
// others; its fault reset (controlword bit 7 edge) clears the communication fault once the cause
// is gone. It is also a SimulatedPlant: advance(ns) is the master's clock (task time).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "deltaplc/canopen/master.hpp"
#include "deltaplc/runtime/io.hpp"

namespace deltaplc::canopen {

struct CanopenIoOptions {
  MasterConfig master;
  std::int64_t lockstep_wait_ns = 0;          ///< > 0: read_inputs waits (wall) for the SYNC answers
  std::int64_t startup_timeout_ns = 5'000'000'000;
};

class CanopenIo final : public runtime::IoDriver, public runtime::SimulatedPlant {
 public:
  static constexpr std::size_t kInputBlock = 32, kOutputBlock = 16, kEStopByte = 96;

  CanopenIo(Transport& bus, CanopenIoOptions options);

  /// NMT + SDO start-up of every drive (blocking, bounded by startup_timeout_ns). false: the
  /// reason in error(); the failed nodes read as faulted drives.
  bool start();
  const std::string& error() const { return error_; }

  void read_inputs(runtime::IoImage& image) override;
  void write_outputs(const runtime::IoImage& image) override;
  void advance(std::int64_t ns) override { now_ += ns; }

  void set_estop_pressed(bool pressed) noexcept { estop_pressed_ = pressed; }
  void set_lockstep_wait(std::int64_t wall_ns) noexcept { opt_.lockstep_wait_ns = wall_ns; }
  Master& master() noexcept { return master_; }
  const Master& master() const noexcept { return master_; }
  std::int64_t now_ns() const noexcept { return now_; }
  std::uint64_t lockstep_timeouts() const noexcept { return lockstep_timeouts_; }
  /// The bus part of the runtime's JSON summary.
  std::string summary_json() const;

 private:
  Transport& bus_;
  Master master_;
  CanopenIoOptions opt_;
  std::int64_t now_ = 0;
  bool estop_pressed_ = false;
  std::string error_;
  std::uint16_t last_cw_[8] = {};
  std::uint64_t lockstep_timeouts_ = 0;
};

}  // namespace deltaplc::canopen
