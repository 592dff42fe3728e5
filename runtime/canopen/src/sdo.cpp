// deltaplc::canopen — SDO client and server (expedited and segmented transfers).
#include "deltaplc/canopen/sdo.hpp"

#include <algorithm>

#include "deltaplc/canopen/protocol.hpp"

namespace deltaplc::canopen {

namespace {

std::uint16_t frame_index(const CanFrame& f) { return static_cast<std::uint16_t>(f.data[1] | (f.data[2] << 8)); }

void put_mux(std::uint8_t (&b)[8], std::uint16_t index, std::uint8_t sub) {
  b[1] = static_cast<std::uint8_t>(index);
  b[2] = static_cast<std::uint8_t>(index >> 8);
  b[3] = sub;
}
void put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint32_t get_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

}  // namespace

// ------------------------------------------------------------------------------------- client
SdoClient::SdoClient(Transport& bus, std::uint8_t node, std::int64_t timeout_ns)
    : bus_(bus), node_(node), timeout_ns_(timeout_ns) {}

bool SdoClient::request(const std::uint8_t (&b)[8], std::int64_t now_ns) {
  CanFrame f;
  f.id = kCobSdoRx + node_;
  f.dlc = 8;
  std::copy(b, b + 8, f.data.begin());
  deadline_ = now_ns + timeout_ns_;
  return bus_.send(f);
}

void SdoClient::fail(std::uint32_t code, bool send_abort) {
  status_ = SdoStatus::aborted;
  op_ = Op::none;
  abort_ = code;
  by_server_ = !send_abort;
  if (send_abort) {
    ++st_.aborted_by_client;
    std::uint8_t b[8] = {0x80};
    put_mux(b, index_, sub_);
    put_u32(b + 4, code);
    CanFrame f;
    f.id = kCobSdoRx + node_;
    f.dlc = 8;
    std::copy(b, b + 8, f.data.begin());
    bus_.send(f);
  } else {
    ++st_.aborted_by_server;
  }
}

bool SdoClient::download(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t> data, std::int64_t now) {
  if (busy() || data.empty()) return false;
  index_ = index;
  sub_ = sub;
  data_ = std::move(data);
  abort_ = 0;
  by_server_ = false;
  status_ = SdoStatus::busy;
  ++st_.transfers;
  std::uint8_t b[8] = {};
  put_mux(b, index, sub);
  if (data_.size() <= 4) {  // expedited, size indicated
    b[0] = static_cast<std::uint8_t>(0x23 | ((4 - data_.size()) << 2));
    std::copy(data_.begin(), data_.end(), b + 4);
  } else {                  // segmented, size indicated
    b[0] = 0x21;
    put_u32(b + 4, static_cast<std::uint32_t>(data_.size()));
  }
  op_ = Op::download_init;
  pos_ = 0;
  toggle_ = 0;
  if (!request(b, now)) { status_ = SdoStatus::aborted; op_ = Op::none; abort_ = sdo_abort::kGeneral; return false; }
  return true;
}

bool SdoClient::download_value(std::uint16_t index, std::uint8_t sub, std::int64_t value, std::size_t size, std::int64_t now) {
  std::vector<std::uint8_t> d(size);
  encode_le(d.data(), size, value);
  return download(index, sub, std::move(d), now);
}

bool SdoClient::upload(std::uint16_t index, std::uint8_t sub, std::int64_t now) {
  if (busy()) return false;
  index_ = index;
  sub_ = sub;
  data_.clear();
  abort_ = 0;
  by_server_ = false;
  status_ = SdoStatus::busy;
  ++st_.transfers;
  std::uint8_t b[8] = {0x40};
  put_mux(b, index, sub);
  op_ = Op::upload_init;
  toggle_ = 0;
  if (!request(b, now)) { status_ = SdoStatus::aborted; op_ = Op::none; abort_ = sdo_abort::kGeneral; return false; }
  return true;
}

void SdoClient::next_download_segment(std::int64_t now) {
  const std::size_t n = std::min<std::size_t>(7, data_.size() - pos_);
  const bool last = pos_ + n == data_.size();
  std::uint8_t b[8] = {};
  b[0] = static_cast<std::uint8_t>((toggle_ << 4) | ((7 - n) << 1) | (last ? 1 : 0));
  std::copy_n(data_.begin() + static_cast<std::ptrdiff_t>(pos_), n, b + 1);
  pos_ += n;
  op_ = Op::download_segment;
  if (!request(b, now)) fail(sdo_abort::kGeneral, false);
}

bool SdoClient::on_frame(const CanFrame& f, std::int64_t now) {
  if (f.id != kCobSdoTx + node_ || f.ext || f.rtr) return false;
  if (!busy()) { ++st_.unexpected; return true; }
  if (f.dlc != 8) { ++st_.malformed; fail(sdo_abort::kCommand, true); return true; }
  const std::uint8_t cs = f.data[0] >> 5;
  if (cs == 4) {  // abort from the server
    abort_ = get_u32(f.data.data() + 4);
    status_ = SdoStatus::aborted;
    op_ = Op::none;
    by_server_ = true;
    ++st_.aborted_by_server;
    return true;
  }
  const bool mux_frame = op_ == Op::download_init || op_ == Op::upload_init;
  if (mux_frame && (frame_index(f) != index_ || f.data[3] != sub_)) { fail(sdo_abort::kGeneral, true); return true; }
  switch (op_) {
    case Op::download_init:
      if (cs != 3) { fail(sdo_abort::kCommand, true); break; }
      if (data_.size() <= 4) { status_ = SdoStatus::done; op_ = Op::none; ++st_.completed; break; }
      next_download_segment(now);
      break;
    case Op::download_segment:
      if (cs != 1) { fail(sdo_abort::kCommand, true); break; }
      if (((f.data[0] >> 4) & 1u) != toggle_) { fail(sdo_abort::kToggle, true); break; }
      toggle_ ^= 1u;
      if (pos_ == data_.size()) { status_ = SdoStatus::done; op_ = Op::none; ++st_.completed; break; }
      next_download_segment(now);
      break;
    case Op::upload_init: {
      if (cs != 2) { fail(sdo_abort::kCommand, true); break; }
      const bool e = (f.data[0] >> 1) & 1u, s = f.data[0] & 1u;
      if (e) {
        const std::size_t n = s ? 4 - ((f.data[0] >> 2) & 3u) : 4;
        data_.assign(f.data.begin() + 4, f.data.begin() + 4 + static_cast<std::ptrdiff_t>(n));
        status_ = SdoStatus::done;
        op_ = Op::none;
        ++st_.completed;
        break;
      }
      size_known_ = s;
      expected_ = s ? get_u32(f.data.data() + 4) : 0;
      if (expected_ > 65536) { fail(sdo_abort::kOutOfMemory, true); break; }
      std::uint8_t b[8] = {static_cast<std::uint8_t>(0x60 | (toggle_ << 4))};
      op_ = Op::upload_segment;
      if (!request(b, now)) fail(sdo_abort::kGeneral, false);
      break;
    }
    case Op::upload_segment: {
      if (cs != 0) { fail(sdo_abort::kCommand, true); break; }
      if (((f.data[0] >> 4) & 1u) != toggle_) { fail(sdo_abort::kToggle, true); break; }
      const std::size_t n = 7 - ((f.data[0] >> 1) & 7u);
      data_.insert(data_.end(), f.data.begin() + 1, f.data.begin() + 1 + static_cast<std::ptrdiff_t>(n));
      if (data_.size() > 65536 || (size_known_ && data_.size() > expected_)) { fail(sdo_abort::kLengthHigh, true); break; }
      if (f.data[0] & 1u) {
        if (size_known_ && data_.size() != expected_) { fail(sdo_abort::kLength, true); break; }
        status_ = SdoStatus::done;
        op_ = Op::none;
        ++st_.completed;
        break;
      }
      toggle_ ^= 1u;
      std::uint8_t b[8] = {static_cast<std::uint8_t>(0x60 | (toggle_ << 4))};
      if (!request(b, now)) fail(sdo_abort::kGeneral, false);
      break;
    }
    case Op::none: break;
  }
  return true;
}

void SdoClient::poll(std::int64_t now) {
  if (busy() && now >= deadline_) {
    ++st_.timeouts;
    fail(sdo_abort::kTimeout, true);
  }
}

// ------------------------------------------------------------------------------------- server
SdoServer::SdoServer(Transport& bus, std::uint8_t node, ObjectDictionary& od, std::int64_t timeout_ns)
    : bus_(bus), node_(node), od_(od), timeout_ns_(timeout_ns) {}

void SdoServer::respond(const std::uint8_t (&b)[8]) {
  CanFrame f;
  f.id = kCobSdoTx + node_;
  f.dlc = 8;
  std::copy(b, b + 8, f.data.begin());
  bus_.send(f);
}

void SdoServer::abort(std::uint16_t index, std::uint8_t sub, std::uint32_t code) {
  op_ = Op::none;
  last_abort_ = code;
  ++st_.aborts_sent;
  std::uint8_t b[8] = {0x80};
  put_mux(b, index, sub);
  put_u32(b + 4, code);
  respond(b);
}

bool SdoServer::on_frame(const CanFrame& f, std::int64_t now) {
  if (f.id != kCobSdoRx + node_ || f.ext || f.rtr) return false;
  if (silent_) return true;
  ++st_.requests;
  if (f.dlc != 8) { ++st_.malformed; abort(index_, sub_, sdo_abort::kCommand); return true; }
  const std::uint8_t cs = f.data[0] >> 5;
  const std::uint16_t index = frame_index(f);
  const std::uint8_t sub = f.data[3];
  std::uint8_t b[8] = {};
  switch (cs) {
    case 1: {  // initiate download
      const bool e = (f.data[0] >> 1) & 1u, s = f.data[0] & 1u;
      index_ = index;
      sub_ = sub;
      if (e) {
        const OdEntry* entry = od_.find(index, sub);
        const std::size_t n = s ? 4 - ((f.data[0] >> 2) & 3u) : (entry ? std::min<std::size_t>(entry->size, 4) : 4);
        std::vector<std::uint8_t> d(f.data.begin() + 4, f.data.begin() + 4 + static_cast<std::ptrdiff_t>(n));
        if (std::uint32_t a = od_.write(index, sub, d)) { abort(index, sub, a); break; }
        op_ = Op::none;
        b[0] = 0x60;
        put_mux(b, index, sub);
        respond(b);
        break;
      }
      const OdEntry* entry = od_.find(index, sub);
      if (!entry) { abort(index, sub, od_.has_index(index) ? sdo_abort::kNoSubindex : sdo_abort::kNoObject); break; }
      if (entry->access == Access::ro || entry->access == Access::constant) { abort(index, sub, sdo_abort::kReadOnly); break; }
      size_known_ = s;
      expected_ = s ? get_u32(f.data.data() + 4) : 0;
      if (s && expected_ > entry->size) { abort(index, sub, sdo_abort::kLengthHigh); break; }
      buf_.clear();
      toggle_ = 0;
      op_ = Op::download;
      deadline_ = now + timeout_ns_;
      b[0] = 0x60;
      put_mux(b, index, sub);
      respond(b);
      break;
    }
    case 0: {  // download segment
      if (op_ != Op::download) { abort(index_, sub_, sdo_abort::kCommand); break; }
      if (((f.data[0] >> 4) & 1u) != toggle_) { abort(index_, sub_, sdo_abort::kToggle); break; }
      const std::size_t n = 7 - ((f.data[0] >> 1) & 7u);
      buf_.insert(buf_.end(), f.data.begin() + 1, f.data.begin() + 1 + static_cast<std::ptrdiff_t>(n));
      if (buf_.size() > 4096 || (size_known_ && buf_.size() > expected_)) { abort(index_, sub_, sdo_abort::kLengthHigh); break; }
      b[0] = static_cast<std::uint8_t>(0x20 | (toggle_ << 4));
      toggle_ ^= 1u;
      deadline_ = now + timeout_ns_;
      if (f.data[0] & 1u) {
        if (size_known_ && buf_.size() != expected_) { abort(index_, sub_, sdo_abort::kLengthLow); break; }
        if (std::uint32_t a = od_.write(index_, sub_, buf_)) { abort(index_, sub_, a); break; }
        op_ = Op::none;
      }
      respond(b);
      break;
    }
    case 2: {  // initiate upload
      index_ = index;
      sub_ = sub;
      std::vector<std::uint8_t> d;
      if (std::uint32_t a = od_.read(index, sub, d)) { abort(index, sub, a); break; }
      put_mux(b, index, sub);
      if (d.size() <= 4) {
        b[0] = static_cast<std::uint8_t>(0x43 | ((4 - d.size()) << 2));
        std::copy(d.begin(), d.end(), b + 4);
        op_ = Op::none;
      } else {
        b[0] = 0x41;
        put_u32(b + 4, static_cast<std::uint32_t>(d.size()));
        buf_ = std::move(d);
        pos_ = 0;
        toggle_ = 0;
        op_ = Op::upload;
        deadline_ = now + timeout_ns_;
      }
      respond(b);
      break;
    }
    case 3: {  // upload segment
      if (op_ != Op::upload) { abort(index_, sub_, sdo_abort::kCommand); break; }
      if (((f.data[0] >> 4) & 1u) != toggle_) { abort(index_, sub_, sdo_abort::kToggle); break; }
      const std::size_t n = std::min<std::size_t>(7, buf_.size() - pos_);
      const bool last = pos_ + n == buf_.size();
      b[0] = static_cast<std::uint8_t>((toggle_ << 4) | ((7 - n) << 1) | (last ? 1 : 0));
      std::copy_n(buf_.begin() + static_cast<std::ptrdiff_t>(pos_), n, b + 1);
      pos_ += n;
      toggle_ ^= 1u;
      deadline_ = now + timeout_ns_;
      if (last) op_ = Op::none;
      respond(b);
      break;
    }
    case 4:  // abort from the client
      ++st_.aborts_received;
      op_ = Op::none;
      break;
    default:  // 5, 6: block upload/download (not supported), 7: invalid
      abort(index, sub, sdo_abort::kCommand);
      break;
  }
  return true;
}

void SdoServer::poll(std::int64_t now) {
  if (op_ != Op::none && now >= deadline_) abort(index_, sub_, sdo_abort::kTimeout);
}

}  // namespace deltaplc::canopen
