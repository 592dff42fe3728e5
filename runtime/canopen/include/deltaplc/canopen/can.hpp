// deltaplc::canopen — CAN frames and the transport interface the CANopen layers use.
//
// A Transport sends and receives classic CAN 2.0 frames without blocking; wait() blocks until a frame
// is readable or a timeout. Two implementations: SocketCanTransport (socketcan.hpp, Linux PF_CAN raw
// sockets) and InProcessBus endpoints (here; for tests and for the drive simulator in one process).
#pragma once

#include <array>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace deltaplc::canopen {

struct CanFrame {
  std::uint32_t id = 0;  ///< 11-bit identifier (COB-ID); 29-bit with ext
  std::uint8_t dlc = 0;  ///< 0…8
  bool rtr = false;      ///< remote request
  bool ext = false;      ///< 29-bit identifier
  bool err = false;      ///< error frame (SocketCAN CAN_ERR_FLAG; id holds the error class)
  std::array<std::uint8_t, 8> data{};
  std::int64_t t_ns = 0;  ///< receive time (SocketCAN: the kernel's timestamp, CLOCK_REALTIME)
};

[[nodiscard]] CanFrame make_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes);
/// candump-style "123#11223344"
[[nodiscard]] std::string to_string(const CanFrame& f);

struct TransportStats {
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
  std::uint64_t send_errors = 0;   ///< send() refused (buffer full, interface down, ...)
  std::uint64_t rx_dropped = 0;    ///< frames the kernel dropped for a full receive queue (SO_RXQ_OVFL)
  std::uint64_t error_frames = 0;  ///< error frames received
  int last_errno = 0;              ///< errno of the last failed send or receive
  bool link_down = false;          ///< the last send failed with ENETDOWN / ENXIO / ENODEV
};

class Transport {
 public:
  virtual ~Transport() = default;
  /// Queue one frame for transmission; false (counted) if it was not accepted.
  virtual bool send(const CanFrame& f) = 0;
  /// One received frame, without blocking; false when none is pending.
  virtual bool receive(CanFrame& f) = 0;
  /// Block until a frame is readable or timeout_ns passed; true if one is readable.
  virtual bool wait(std::int64_t timeout_ns) = 0;
  [[nodiscard]] virtual TransportStats stats() const = 0;
  /// Between cork() and flush() sends may be queued and handed to the kernel in one system call
  /// (SocketCAN: sendmmsg), so the receivers wake once per burst; flush() reports failures per frame.
  virtual void cork() {}
  virtual void flush() {}
};

/// cork() … flush() for a scope.
class BatchScope {
 public:
  explicit BatchScope(Transport& t) : t_(t) { t_.cork(); }
  ~BatchScope() { t_.flush(); }
  BatchScope(const BatchScope&) = delete;
  BatchScope& operator=(const BatchScope&) = delete;

 private:
  Transport& t_;
};

class InProcessEndpoint;

/// An in-process CAN bus: a frame sent by one endpoint reaches every other endpoint (no loopback to
/// the sender, as a CAN controller without self-reception). Thread-safe. Test hooks: a link-down
/// switch (every send fails with ENETDOWN), a filter that drops frames on the wire, a frame log.
class InProcessBus {
 public:
  std::unique_ptr<InProcessEndpoint> attach(std::size_t rx_queue_limit = 4096);
  void set_link_down(bool down);
  /// Return false to lose a frame on the wire (it reaches nobody).
  void set_wire_filter(std::function<bool(const CanFrame&)> keep);
  /// Every frame put on the wire, in order (candump's view), if enabled.
  void set_logging(bool on);
  std::vector<CanFrame> log() const;
  std::uint64_t frames_on_wire() const;

 private:
  friend class InProcessEndpoint;
  bool deliver(InProcessEndpoint* from, const CanFrame& f);
  void detach(InProcessEndpoint* ep);
  mutable std::mutex mu_;
  std::vector<InProcessEndpoint*> eps_;
  bool down_ = false;
  bool logging_ = false;
  std::vector<CanFrame> log_;
  std::uint64_t wire_ = 0;
  std::function<bool(const CanFrame&)> keep_;
};

class InProcessEndpoint final : public Transport {
 public:
  ~InProcessEndpoint() override;
  bool send(const CanFrame& f) override;
  bool receive(CanFrame& f) override;
  bool wait(std::int64_t timeout_ns) override;
  TransportStats stats() const override;
  /// Called by wait() before it blocks: lets a peer in the same thread (a drive simulator stepped by
  /// the test) answer the frames sent so far.
  void set_wait_hook(std::function<void()> hook) { hook_ = std::move(hook); }

 private:
  friend class InProcessBus;
  InProcessEndpoint(InProcessBus* bus, std::size_t limit) : bus_(bus), limit_(limit) {}
  void push(const CanFrame& f);  // from the bus, under the bus lock
  InProcessBus* bus_;
  std::size_t limit_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<CanFrame> q_;
  TransportStats st_;
  std::function<void()> hook_;
};

}  // namespace deltaplc::canopen
