// deltaplc::canopen — SDO (CiA 301 7.2.4): a client for the master (expedited and segmented
// download/upload, one transfer at a time, timeout, abort codes both ways) and a server over an
// ObjectDictionary for the drive simulator. Block transfer is not implemented: the server refuses it
// with abort 0x05040001. Neither blocks: frames go in through on_frame, time through poll.
#pragma once

#include <cstdint>
#include <vector>

#include "deltaplc/canopen/can.hpp"
#include "deltaplc/canopen/od.hpp"

namespace deltaplc::canopen {

enum class SdoStatus : std::uint8_t { idle, busy, done, aborted };

struct SdoClientStats {
  std::uint64_t transfers = 0, completed = 0, aborted_by_server = 0, aborted_by_client = 0, timeouts = 0;
  std::uint64_t malformed = 0;   ///< responses with DLC != 8
  std::uint64_t unexpected = 0;  ///< responses while idle (ignored)
};

class SdoClient {
 public:
  SdoClient(Transport& bus, std::uint8_t node, std::int64_t timeout_ns = 100'000'000);

  /// Start a transfer (false if one is running or the request could not be sent).
  bool download(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t> data, std::int64_t now_ns);
  bool download_value(std::uint16_t index, std::uint8_t sub, std::int64_t value, std::size_t size, std::int64_t now_ns);
  bool upload(std::uint16_t index, std::uint8_t sub, std::int64_t now_ns);

  /// A frame from the bus; true if it was this server's response COB-ID (0x580 + node).
  bool on_frame(const CanFrame& f, std::int64_t now_ns);
  /// Time: a transfer without a response for timeout_ns is aborted (0x05040000, sent to the server).
  void poll(std::int64_t now_ns);

  SdoStatus status() const { return status_; }
  bool busy() const { return status_ == SdoStatus::busy; }
  std::uint32_t abort_code() const { return abort_; }
  bool aborted_by_server() const { return by_server_; }
  const std::vector<std::uint8_t>& data() const { return data_; }  ///< uploaded bytes
  std::uint16_t index() const { return index_; }
  std::uint8_t subindex() const { return sub_; }
  /// Back to idle after done / aborted.
  void clear() { if (status_ != SdoStatus::busy) status_ = SdoStatus::idle; }
  const SdoClientStats& stats() const { return st_; }
  std::uint8_t node() const { return node_; }

 private:
  void fail(std::uint32_t code, bool send_abort);
  bool request(const std::uint8_t (&b)[8], std::int64_t now_ns);
  void next_download_segment(std::int64_t now_ns);

  Transport& bus_;
  std::uint8_t node_;
  std::int64_t timeout_ns_;
  enum class Op : std::uint8_t { none, download_init, download_segment, upload_init, upload_segment } op_ = Op::none;
  SdoStatus status_ = SdoStatus::idle;
  std::uint16_t index_ = 0;
  std::uint8_t sub_ = 0;
  std::vector<std::uint8_t> data_;
  std::size_t pos_ = 0, expected_ = 0;
  bool size_known_ = false;
  std::uint8_t toggle_ = 0;
  std::int64_t deadline_ = 0;
  std::uint32_t abort_ = 0;
  bool by_server_ = false;
  SdoClientStats st_;
};

struct SdoServerStats {
  std::uint64_t requests = 0, aborts_sent = 0, malformed = 0, aborts_received = 0;
};

class SdoServer {
 public:
  SdoServer(Transport& bus, std::uint8_t node, ObjectDictionary& od, std::int64_t timeout_ns = 1'000'000'000);
  /// A frame from the bus; true if it was this server's request COB-ID (0x600 + node).
  bool on_frame(const CanFrame& f, std::int64_t now_ns);
  void poll(std::int64_t now_ns);  ///< aborts a segmented transfer the client left hanging
  const SdoServerStats& stats() const { return st_; }
  std::uint32_t last_abort() const { return last_abort_; }
  /// The drive simulator's "silent" fault: nothing is answered.
  void set_silent(bool s) { silent_ = s; }

 private:
  void respond(const std::uint8_t (&b)[8]);
  void abort(std::uint16_t index, std::uint8_t sub, std::uint32_t code);

  Transport& bus_;
  std::uint8_t node_;
  ObjectDictionary& od_;
  std::int64_t timeout_ns_;
  enum class Op : std::uint8_t { none, download, upload } op_ = Op::none;
  std::uint16_t index_ = 0;
  std::uint8_t sub_ = 0;
  std::vector<std::uint8_t> buf_;
  std::size_t pos_ = 0, expected_ = 0;
  bool size_known_ = false;
  std::uint8_t toggle_ = 0;
  std::int64_t deadline_ = 0;
  std::uint32_t last_abort_ = 0;
  bool silent_ = false;
  SdoServerStats st_;
};

}  // namespace deltaplc::canopen
