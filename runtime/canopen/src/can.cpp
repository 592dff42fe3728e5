// deltaplc::canopen — frames and the in-process bus.
#include "deltaplc/canopen/can.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>

#include "deltaplc/canopen/protocol.hpp"

namespace deltaplc::canopen {

CanFrame make_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(std::min<std::size_t>(bytes.size(), 8));
  std::copy_n(bytes.begin(), f.dlc, f.data.begin());
  return f;
}

std::string to_string(const CanFrame& f) {
  char buf[64];
  int n = std::snprintf(buf, sizeof buf, f.ext ? "%08X#" : "%03X#", static_cast<unsigned>(f.id));
  if (f.rtr) { buf[n++] = 'R'; buf[n] = 0; }
  for (int i = 0; i < f.dlc && !f.rtr; ++i) n += std::snprintf(buf + n, sizeof buf - n, "%02X", f.data[i]);
  return buf;
}

const char* to_string(NmtState s) {
  switch (s) {
    case NmtState::bootup: return "boot-up";
    case NmtState::stopped: return "stopped";
    case NmtState::operational: return "operational";
    case NmtState::preoperational: return "pre-operational";
    default: return "unknown";
  }
}

const char* sdo_abort_text(std::uint32_t code) {
  switch (code) {
    case sdo_abort::kToggle: return "toggle bit not alternated";
    case sdo_abort::kTimeout: return "SDO protocol timed out";
    case sdo_abort::kCommand: return "client/server command specifier not valid or unknown";
    case sdo_abort::kOutOfMemory: return "out of memory";
    case sdo_abort::kUnsupportedAccess: return "unsupported access to an object";
    case sdo_abort::kWriteOnly: return "attempt to read a write only object";
    case sdo_abort::kReadOnly: return "attempt to write a read only object";
    case sdo_abort::kNoObject: return "object does not exist in the object dictionary";
    case sdo_abort::kNotMappable: return "object cannot be mapped to the PDO";
    case sdo_abort::kPdoLength: return "number and length of objects to be mapped exceeds PDO length";
    case sdo_abort::kLength: return "data type does not match, length of service parameter does not match";
    case sdo_abort::kLengthHigh: return "data type does not match, length of service parameter too high";
    case sdo_abort::kLengthLow: return "data type does not match, length of service parameter too low";
    case sdo_abort::kNoSubindex: return "sub-index does not exist";
    case sdo_abort::kInvalidValue: return "invalid value for parameter";
    case sdo_abort::kValueHigh: return "value of parameter written too high";
    case sdo_abort::kValueLow: return "value of parameter written too low";
    case sdo_abort::kGeneral: return "general error";
    case sdo_abort::kDeviceState: return "data cannot be transferred because of the present device state";
    default: return "unknown abort code";
  }
}

// ------------------------------------------------------------------------------- in-process bus
std::unique_ptr<InProcessEndpoint> InProcessBus::attach(std::size_t limit) {
  std::unique_ptr<InProcessEndpoint> ep(new InProcessEndpoint(this, limit));
  std::lock_guard<std::mutex> l(mu_);
  eps_.push_back(ep.get());
  return ep;
}

void InProcessBus::detach(InProcessEndpoint* ep) {
  std::lock_guard<std::mutex> l(mu_);
  eps_.erase(std::remove(eps_.begin(), eps_.end(), ep), eps_.end());
}

void InProcessBus::set_link_down(bool down) { std::lock_guard<std::mutex> l(mu_); down_ = down; }
void InProcessBus::set_wire_filter(std::function<bool(const CanFrame&)> keep) {
  std::lock_guard<std::mutex> l(mu_);
  keep_ = std::move(keep);
}
void InProcessBus::set_logging(bool on) { std::lock_guard<std::mutex> l(mu_); logging_ = on; }
std::vector<CanFrame> InProcessBus::log() const { std::lock_guard<std::mutex> l(mu_); return log_; }
std::uint64_t InProcessBus::frames_on_wire() const { std::lock_guard<std::mutex> l(mu_); return wire_; }

bool InProcessBus::deliver(InProcessEndpoint* from, const CanFrame& f) {
  std::lock_guard<std::mutex> l(mu_);
  if (down_) return false;
  ++wire_;
  if (logging_) log_.push_back(f);
  if (keep_ && !keep_(f)) return true;  // lost on the wire: the sender cannot tell
  for (InProcessEndpoint* ep : eps_)
    if (ep != from) ep->push(f);
  return true;
}

InProcessEndpoint::~InProcessEndpoint() { bus_->detach(this); }

void InProcessEndpoint::push(const CanFrame& f) {
  {
    std::lock_guard<std::mutex> l(mu_);
    if (q_.size() >= limit_) { ++st_.rx_dropped; return; }
    CanFrame g = f;
    g.t_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                 std::chrono::steady_clock::now().time_since_epoch()).count();
    q_.push_back(g);
  }
  cv_.notify_one();
}

bool InProcessEndpoint::send(const CanFrame& f) {
  const bool ok = f.dlc <= 8 && bus_->deliver(this, f);
  std::lock_guard<std::mutex> l(mu_);
  if (ok) { ++st_.sent; st_.link_down = false; }
  else {
    ++st_.send_errors;
    st_.last_errno = f.dlc > 8 ? EINVAL : ENETDOWN;
    st_.link_down = f.dlc <= 8;
  }
  return ok;
}

bool InProcessEndpoint::receive(CanFrame& f) {
  std::lock_guard<std::mutex> l(mu_);
  if (q_.empty()) return false;
  f = q_.front();
  q_.pop_front();
  ++st_.received;
  if (f.err) ++st_.error_frames;
  return true;
}

bool InProcessEndpoint::wait(std::int64_t timeout_ns) {
  if (hook_) hook_();
  std::unique_lock<std::mutex> l(mu_);
  return cv_.wait_for(l, std::chrono::nanoseconds(std::max<std::int64_t>(timeout_ns, 0)), [this] { return !q_.empty(); });
}

TransportStats InProcessEndpoint::stats() const { std::lock_guard<std::mutex> l(mu_); return st_; }

}  // namespace deltaplc::canopen
