// deltaplc-runtime: CanopenIo — the drives on the bus ↔ the process image.
#include "deltaplc/canopen/canopen_io.hpp"

#include <cstring>
#include <sstream>

namespace deltaplc::canopen {

namespace {

struct Slot { std::size_t offset, size; };
// plc/README.md, per drive block (same as runtime/plant_io).
constexpr Slot kInSlot[kInputCount] = {{0, 2}, {2, 1}, {4, 4}, {8, 4}, {12, 2}, {14, 2}, {16, 4}, {20, 2}, {24, 4}};
constexpr Slot kOutSlot[kOutputCount] = {{0, 2}, {2, 1}, {4, 2}, {6, 2}};

void put(std::uint8_t* a, std::size_t n, std::size_t at, std::size_t size, std::int64_t v) {
  if (at + size <= n) encode_le(a + at, size, v);
}
std::int64_t get(const std::uint8_t* a, std::size_t n, std::size_t at, std::size_t size, bool is_signed) {
  return at + size <= n ? decode_le(a + at, size, is_signed) : 0;
}

}  // namespace

CanopenIo::CanopenIo(Transport& bus, CanopenIoOptions options) : bus_(bus), master_(bus, options.master), opt_(std::move(options)) {}

bool CanopenIo::start() {
  const bool ok = master_.run_startup(now_, opt_.startup_timeout_ns);
  if (!ok) {
    std::ostringstream os;
    for (std::size_t i = 0; i < master_.node_count(); ++i) {
      const NodeStatus& n = master_.node(i);
      if (n.phase == NodePhase::operational) continue;
      os << (os.tellp() > 0 ? "; " : "") << "node " << int(n.id) << ": "
         << (n.startup_error.empty() ? (n.phase == NodePhase::configuring ? "no answer to the SDO start-up" : to_string(n.phase))
                                     : n.startup_error);
    }
    error_ = os.str();
  }
  return ok;
}

void CanopenIo::read_inputs(runtime::IoImage& image) {
  if (opt_.lockstep_wait_ns > 0 && !master_.wait_sync_answers(now_, opt_.lockstep_wait_ns)) ++lockstep_timeouts_;
  master_.poll(now_);
  std::uint8_t* in = image.data(runtime::IoArea::Input);
  const std::size_t n = image.size(runtime::IoArea::Input);
  for (std::size_t d = 0; d < master_.node_count() && d < 3; ++d) {
    const NodeStatus& s = master_.node(d);
    const std::size_t b = kInputBlock * d;
    for (std::size_t k = 0; k < kInputCount; ++k) put(in, n, b + kInSlot[k].offset, kInSlot[k].size, s.inputs[k]);
    if (s.comm_fault) {  // the node reads as a drive in Fault, the EMCY code as its error code
      put(in, n, b + 0, 2, 0x0008);
      put(in, n, b + 14, 2, s.comm_fault);
    } else if (s.phase != NodePhase::operational) {
      put(in, n, b + 0, 2, 0x0000);  // not ready to switch on
    }
  }
  if (kEStopByte < n) {
    if (estop_pressed_) in[kEStopByte] &= static_cast<std::uint8_t>(~1u);
    else in[kEStopByte] |= 1u;
  }
}

void CanopenIo::write_outputs(const runtime::IoImage& image) {
  const std::uint8_t* out = image.data(runtime::IoArea::Output);
  const std::size_t n = image.size(runtime::IoArea::Output);
  for (std::size_t d = 0; d < master_.node_count() && d < 3; ++d) {
    const std::size_t b = kOutputBlock * d;
    for (std::size_t k = 0; k < kOutputCount; ++k) {
      const ObjectRef r = object_ref(static_cast<OutputObject>(k));
      master_.set_output(d, static_cast<OutputObject>(k), get(out, n, b + kOutSlot[k].offset, kOutSlot[k].size, r.is_signed));
    }
    const auto cw = static_cast<std::uint16_t>(master_.output(d, OutputObject::controlword));
    if ((cw & 0x80) && !(last_cw_[d] & 0x80)) master_.fault_reset(d, now_);
    last_cw_[d] = cw;
  }
  master_.send_cycle(now_);
}

std::string CanopenIo::summary_json() const {
  std::ostringstream os;
  const TransportStats t = bus_.stats();
  const MasterStats& m = master_.stats();
  os << "{\"syncs\": " << m.syncs << ", \"rpdos\": " << m.rpdos << ", \"sdo_transfers\": " << m.sdo_transfers
     << ", \"unknown_cob_id\": " << m.unknown_cob << ", \"malformed\": " << m.malformed
     << ", \"error_frames\": " << m.error_frames << ", \"lockstep_timeouts\": " << lockstep_timeouts_
     << ", \"transport\": {\"sent\": " << t.sent << ", \"received\": " << t.received
     << ", \"send_errors\": " << t.send_errors << ", \"rx_dropped\": " << t.rx_dropped
     << ", \"link_down\": " << (t.link_down ? "true" : "false") << "}, \"nodes\": [";
  for (std::size_t i = 0; i < master_.node_count(); ++i) {
    const NodeStatus& s = master_.node(i);
    os << (i ? ", " : "") << "{\"id\": " << int(s.id) << ", \"phase\": \"" << to_string(s.phase)
       << "\", \"nmt\": \"" << to_string(s.nmt) << "\", \"mode_confirmed\": " << (s.mode_confirmed ? "true" : "false")
       << ", \"comm_fault\": " << s.comm_fault << ", \"comm_faults_raised\": " << s.comm_faults_raised
       << ", \"skipped_optional\": " << s.skipped_optional
       << ", \"emcy_count\": " << s.emcy_count << ", \"last_emcy\": " << s.last_emcy
       << ", \"tpdo_received\": " << s.tpdo_received << ", \"tpdo_malformed\": " << s.tpdo_malformed
       << ", \"heartbeats\": " << s.heartbeats << ", \"bootups\": " << s.bootups << "}";
  }
  os << "]}";
  return os.str();
}

}  // namespace deltaplc::canopen
