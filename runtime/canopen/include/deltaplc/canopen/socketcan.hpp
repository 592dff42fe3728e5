// deltaplc::canopen — SocketCAN transport (Linux): a PF_CAN / SOCK_RAW / CAN_RAW socket bound to
// one interface, non-blocking, with receive filters, kernel receive timestamps (SO_TIMESTAMPNS),
// SO_RXQ_OVFL drop counting and error frames (CAN_ERR_FLAG) received and counted. Optionally the
// kernel's broadcast manager (CAN_BCM) sends the SYNC cyclically (start_bcm_sync).
#pragma once

#include <cstdint>
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

#include "deltaplc/canopen/can.hpp"

namespace deltaplc::canopen {

struct CanFilterSpec {
  std::uint32_t id = 0, mask = 0;  ///< receive a frame if (frame.id & mask) == (id & mask)
};

class SocketCanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SocketCanTransport final : public Transport {
 public:
  /// Opens and binds; throws SocketCanError with the reason (no AF_CAN in the kernel, no such
  /// interface, ...). Empty filters: everything.
  explicit SocketCanTransport(const std::string& iface, const std::vector<CanFilterSpec>& filters = {});
  ~SocketCanTransport() override;
  SocketCanTransport(const SocketCanTransport&) = delete;
  SocketCanTransport& operator=(const SocketCanTransport&) = delete;

  bool send(const CanFrame& f) override;
  bool receive(CanFrame& f) override;
  bool wait(std::int64_t timeout_ns) override;
  TransportStats stats() const override { return st_; }
  void cork() override { corked_ = true; }
  void flush() override;

  /// Cyclic SYNC (COB-ID 0x080, DLC 0) by CAN_BCM TX_SETUP every period_ns; throws on failure.
  void start_bcm_sync(std::int64_t period_ns);
  void stop_bcm_sync();
  const std::string& interface_name() const { return iface_; }
  int fd() const { return fd_; }

 private:
  std::string iface_;
  int fd_ = -1;
  int bcm_fd_ = -1;
  int ifindex_ = 0;
  std::uint32_t last_drop_count_ = 0;
  bool corked_ = false;
  std::vector<CanFrame> out_;      // corked sends
  std::vector<CanFrame> in_;       // received by one recvmmsg, served by receive()
  std::size_t in_pos_ = 0;
  bool fetch();
  TransportStats st_;
};

}  // namespace deltaplc::canopen
