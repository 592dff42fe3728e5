// deltaplc::canopen — SocketCAN raw socket and CAN_BCM cyclic SYNC.
#include "deltaplc/canopen/socketcan.hpp"

#include <linux/can.h>
#include <linux/can/bcm.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstring>

#include "deltaplc/canopen/protocol.hpp"

namespace deltaplc::canopen {

namespace {
[[noreturn]] void fail(const std::string& what) {
  throw SocketCanError(what + ": " + std::strerror(errno));
}
bool link_error(int e) { return e == ENETDOWN || e == ENXIO || e == ENODEV; }
}  // namespace

CanFrame decode_frame(const can_frame& cf, msghdr& msg, std::uint32_t& last_drop, TransportStats& st_);

SocketCanTransport::SocketCanTransport(const std::string& iface, const std::vector<CanFilterSpec>& filters) : iface_(iface) {
  if (iface.empty() || iface.size() >= IFNAMSIZ) throw SocketCanError("socketcan: bad interface name '" + iface + "'");
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) fail("socketcan: socket(PF_CAN, SOCK_RAW, CAN_RAW)");
  ifindex_ = static_cast<int>(::if_nametoindex(iface.c_str()));
  if (ifindex_ == 0) { const int e = errno; ::close(fd_); errno = e; fail("socketcan: interface '" + iface + "'"); }
  if (!filters.empty()) {
    std::vector<can_filter> f;
    for (const CanFilterSpec& s : filters) f.push_back(can_filter{s.id, s.mask | CAN_EFF_FLAG | CAN_RTR_FLAG});
    if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, f.data(), static_cast<socklen_t>(f.size() * sizeof(can_filter))) < 0)
      fail("socketcan: CAN_RAW_FILTER");
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;  // every error class as an error frame
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) < 0) fail("socketcan: CAN_RAW_ERR_FILTER");
  const int one = 1;
  if (::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one) < 0) fail("socketcan: SO_TIMESTAMPNS");
  if (::setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one) < 0) fail("socketcan: SO_RXQ_OVFL");
  // A deep receive queue (1 MiB, as root beyond rmem_max): a descheduled task must not lose frames.
  const int rcvbuf = 1 << 20;
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &rcvbuf, sizeof rcvbuf) < 0)
    (void)::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex_;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) fail("socketcan: bind to '" + iface + "'");
}

SocketCanTransport::~SocketCanTransport() {
  if (bcm_fd_ >= 0) ::close(bcm_fd_);
  if (fd_ >= 0) ::close(fd_);
}

bool SocketCanTransport::send(const CanFrame& f) {
  if (corked_) {
    out_.push_back(f);
    return !st_.link_down;  // the result is known at flush(); a link known to be down refuses at once
  }
  can_frame cf{};
  cf.can_id = f.id | (f.ext ? CAN_EFF_FLAG : 0) | (f.rtr ? CAN_RTR_FLAG : 0);
  cf.can_dlc = f.dlc > 8 ? 8 : f.dlc;
  std::memcpy(cf.data, f.data.data(), 8);
  const ssize_t n = ::write(fd_, &cf, sizeof cf);
  if (n == static_cast<ssize_t>(sizeof cf)) {
    ++st_.sent;
    st_.link_down = false;
    return true;
  }
  ++st_.send_errors;
  st_.last_errno = errno;
  if (link_error(errno)) st_.link_down = true;
  return false;
}

void SocketCanTransport::flush() {
  corked_ = false;
  constexpr std::size_t kMax = 64;
  std::size_t at = 0;
  while (at < out_.size()) {
    const std::size_t n = std::min(kMax, out_.size() - at);
    can_frame cf[kMax] = {};
    iovec iov[kMax];
    mmsghdr mm[kMax] = {};
    for (std::size_t k = 0; k < n; ++k) {
      const CanFrame& f = out_[at + k];
      cf[k].can_id = f.id | (f.ext ? CAN_EFF_FLAG : 0) | (f.rtr ? CAN_RTR_FLAG : 0);
      cf[k].can_dlc = f.dlc > 8 ? 8 : f.dlc;
      std::memcpy(cf[k].data, f.data.data(), 8);
      iov[k] = iovec{&cf[k], sizeof(can_frame)};
      mm[k].msg_hdr.msg_iov = &iov[k];
      mm[k].msg_hdr.msg_iovlen = 1;
    }
    const int sent = ::sendmmsg(fd_, mm, static_cast<unsigned>(n), MSG_DONTWAIT);
    if (sent <= 0) {  // the first frame failed: count it, try the rest
      ++st_.send_errors;
      st_.last_errno = errno;
      if (link_error(errno)) st_.link_down = true;
      ++at;
      continue;
    }
    st_.sent += static_cast<std::uint64_t>(sent);
    st_.link_down = false;
    at += static_cast<std::size_t>(sent);
  }
  out_.clear();
}

bool SocketCanTransport::fetch() {
  constexpr std::size_t kMax = 64;
  constexpr std::size_t kCtrl = CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t));
  can_frame cf[kMax];
  iovec iov[kMax];
  alignas(cmsghdr) char ctrl[kMax][kCtrl];
  mmsghdr mm[kMax] = {};
  for (std::size_t k = 0; k < kMax; ++k) {
    iov[k] = iovec{&cf[k], sizeof(can_frame)};
    mm[k].msg_hdr.msg_iov = &iov[k];
    mm[k].msg_hdr.msg_iovlen = 1;
    mm[k].msg_hdr.msg_control = ctrl[k];
    mm[k].msg_hdr.msg_controllen = kCtrl;
  }
  const int n = ::recvmmsg(fd_, mm, kMax, MSG_DONTWAIT, nullptr);
  if (n <= 0) {
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      st_.last_errno = errno;
      if (link_error(errno)) st_.link_down = true;
    }
    return false;
  }
  in_.clear();
  in_pos_ = 0;
  for (int k = 0; k < n; ++k) {
    if (mm[k].msg_len != sizeof(can_frame)) continue;
    in_.push_back(decode_frame(cf[k], mm[k].msg_hdr, last_drop_count_, st_));
  }
  return !in_.empty();
}

CanFrame decode_frame(const can_frame& cf, msghdr& msg, std::uint32_t& last_drop, TransportStats& st_) {
  CanFrame f{};
  f.err = (cf.can_id & CAN_ERR_FLAG) != 0;
  f.ext = (cf.can_id & CAN_EFF_FLAG) != 0;
  f.rtr = (cf.can_id & CAN_RTR_FLAG) != 0;
  f.id = cf.can_id & (f.err ? CAN_ERR_MASK : f.ext ? CAN_EFF_MASK : CAN_SFF_MASK);
  f.dlc = cf.can_dlc > 8 ? 8 : cf.can_dlc;
  std::memcpy(f.data.data(), cf.data, 8);
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_TIMESTAMPNS) {
      timespec ts;
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      f.t_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t drops;
      std::memcpy(&drops, CMSG_DATA(c), sizeof drops);
      st_.rx_dropped += drops - last_drop;  // the kernel's counter is cumulative per socket
      last_drop = drops;
    }
  }
  return f;
}

bool SocketCanTransport::receive(CanFrame& f) {
  if (in_pos_ >= in_.size() && !fetch()) return false;
  f = in_[in_pos_++];
  ++st_.received;
  if (f.err) ++st_.error_frames;
  return true;
}

bool SocketCanTransport::wait(std::int64_t timeout_ns) {
  if (in_pos_ < in_.size()) return true;
  pollfd p{fd_, POLLIN, 0};
  const int ms = timeout_ns <= 0 ? 0 : static_cast<int>((timeout_ns + 999'999) / 1'000'000);
  return ::poll(&p, 1, ms) > 0 && (p.revents & POLLIN);
}

void SocketCanTransport::start_bcm_sync(std::int64_t period_ns) {
  if (bcm_fd_ < 0) {
    bcm_fd_ = ::socket(PF_CAN, SOCK_DGRAM | SOCK_CLOEXEC, CAN_BCM);
    if (bcm_fd_ < 0) fail("socketcan: socket(PF_CAN, SOCK_DGRAM, CAN_BCM)");
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifindex_;
    if (::connect(bcm_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) fail("socketcan: connect CAN_BCM");
  }
  alignas(bcm_msg_head) std::uint8_t buf[sizeof(bcm_msg_head) + sizeof(can_frame)] = {};
  auto& head = *reinterpret_cast<bcm_msg_head*>(buf);
  auto& frame = *reinterpret_cast<can_frame*>(buf + sizeof(bcm_msg_head));
  struct { bcm_msg_head& head; can_frame& frame; } msg{head, frame};
  msg.head.opcode = TX_SETUP;
  msg.head.flags = SETTIMER | STARTTIMER;
  msg.head.count = 0;
  msg.head.ival2.tv_sec = period_ns / 1'000'000'000;
  msg.head.ival2.tv_usec = (period_ns % 1'000'000'000) / 1000;
  msg.head.can_id = kCobSync;
  msg.head.nframes = 1;
  msg.frame.can_id = kCobSync;
  msg.frame.can_dlc = 0;
  if (::write(bcm_fd_, buf, sizeof buf) != static_cast<ssize_t>(sizeof buf)) fail("socketcan: CAN_BCM TX_SETUP");
}

void SocketCanTransport::stop_bcm_sync() {
  if (bcm_fd_ < 0) return;
  bcm_msg_head head{};
  head.opcode = TX_DELETE;
  head.can_id = kCobSync;
  (void)::write(bcm_fd_, &head, sizeof head);
}

}  // namespace deltaplc::canopen
