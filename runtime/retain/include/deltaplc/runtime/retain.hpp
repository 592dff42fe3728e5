// deltaplc-runtime: RETAIN variables (IEC 61131-3: kept over a warm restart, initialised by a cold
// one). A snapshot of every retained variable is taken at the end of an I/O-task cycle (the program
// is between two cycles there) and written by a non-real-time thread, periodically and at shutdown,
// alternately to two files PATH.a and PATH.b (each write: in place + fdatasync when the size is
// unchanged, else truncate + write + fsync). Each copy carries
// a sequence number, the program's hash and a CRC-32, so a power cut at any instant leaves the other
// copy valid; load() picks the valid copy with the highest sequence. Format: runtime/README.md.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "deltaplc/runtime/runtime.hpp"
#include "deltaplc/runtime/stats.hpp"
#include "deltaplc/runtime/variables.hpp"

namespace deltaplc::runtime {

std::uint32_t crc32(const void* data, std::size_t n, std::uint32_t crc = 0) noexcept;

struct RetainRecord {
  std::string name;      // full variable name
  std::string iec_type;  // declared type ("UDINT", "STRING[16]", "E_State")
  iec::TypeCode code;
  std::string bytes;     // raw storage (Variable::size())
};

struct RetainCopy {
  std::uint64_t sequence = 0;
  std::int64_t task_ns = 0;  // task clock of the snapshot
  std::int64_t wall_ns = 0;  // CLOCK_REALTIME of the snapshot
  std::string program_hash;  // hex SHA-256
  std::vector<RetainRecord> records;
};

std::string encode_retain(const RetainCopy& c);
// False with the reason ("too short", "bad magic", "CRC mismatch") when `data` is no valid copy.
bool decode_retain(std::string_view data, RetainCopy& out, std::string& why);

class RetainStore {
 public:
  explicit RetainStore(std::string path);  // copies at path + ".a" and path + ".b"
  struct Loaded {
    std::optional<RetainCopy> copy;  // the newest valid copy
    std::string file;                // which
    std::vector<std::string> notes;  // what was wrong with the other(s)
  };
  Loaded load();                     // also sets where the next save goes
  // Writes the copy (its sequence is set here) to the slot not holding the newest valid copy.
  // False with errno-based `error` on failure. save_split_delay_ns > 0: sleep between the two
  // halves of the write (fault injection: a slow medium, so that power-cut tests hit saves).
  bool save(RetainCopy& c, std::string& error, std::int64_t save_split_delay_ns = 0);
  const std::string& path() const noexcept { return path_; }
  std::uint64_t last_sequence() const noexcept { return sequence_; }

 private:
  std::string path_;
  std::uint64_t sequence_ = 0;
  int next_slot_ = 0;
  bool dir_synced_ = false;
};

// A hash of the variable table's retained names and types: the program hash of an application
// whose ST sources are not at hand (the ones linked into the runtime).
std::string layout_hash(const VariableTable& table);

struct RestoreResult {
  std::size_t restored = 0;  // by name, type and size
  std::size_t missing = 0;   // retained variables of the program that the copy does not have
  std::size_t dropped = 0;   // records of the copy the program no longer has (or with another type)
};
// Writes the copy's values into the table's retained variables. Only while no task runs.
RestoreResult restore_retain(const RetainCopy& c, const VariableTable& table);
// The current values of the table's retained variables. Only while no task runs.
RetainCopy capture_retain(const VariableTable& table, std::string program_hash, std::int64_t task_ns);

// What the saver measured (RetainSaver::timing()): the duration of every periodic save (snapshot
// request to the end of fsync), and how late the snapshots were against their slot.
struct RetainTiming {
  std::uint64_t saves = 0;
  std::int64_t save_max_ns = 0, save_p99_ns = 0, save_p50_ns = 0;
  std::uint64_t late_snapshots = 0;  // a save outlasted its period: the next slot's snapshot was late
  std::int64_t lateness_max_ns = 0;  // snapshot start - its slot time, worst case
  bool realtime_thread = false;      // the saver runs at SCHED_FIFO 1 (else an ordinary thread)
};

// Saves a running program's retained variables every period from its own thread. Install as the
// runtime's cycle observer: the snapshot is copied at the end of an I/O-task cycle (no allocation).
// Snapshots follow a fixed schedule: slot k at start + k * period (steady clock), whatever the saves
// took; when a save outlasts its period, the overdue slot's snapshot is taken at once (late,
// counted) and the schedule goes on at the next slot of the grid — never back-to-back catch-up. So a
// copy is at most one period plus one save duration old, a power cut included.
class RetainSaver final : public CycleObserver {
 public:
  // trace: one stderr line per save (sequence, lateness, duration) — for the power-cut campaign.
  RetainSaver(RetainStore& store, const VariableTable& table, std::size_t io_task, std::string program_hash,
              std::int64_t period_ns, std::int64_t save_split_delay_ns = 0, bool trace = false);
  ~RetainSaver() override;
  void start();
  // Stops the thread; then (tasks must be stopped) writes the final copy. False if that failed.
  bool stop_and_save_final(std::int64_t task_ns, std::string& error);
  void cycle_finished(const CycleInfo& info) override;

  std::uint64_t saves() const noexcept { return saves_.load(); }
  std::uint64_t failures() const noexcept { return failures_.load(); }
  std::string last_error() const;
  RetainTiming timing() const;

 private:
  void loop();
  RetainStore& store_;
  std::vector<const Variable*> vars_;
  std::size_t io_task_;
  std::string hash_;
  std::int64_t period_ns_, split_delay_ns_;
  bool trace_;
  std::vector<unsigned char> buffer_;  // snapshot, variables back to back
  std::atomic<int> state_{0};          // 0 idle, 1 requested, 2 taken
  std::int64_t snap_task_ns_ = 0, snap_wall_ns_ = 0;
  std::atomic<bool> stop_{false};
  std::mutex m_;
  std::condition_variable cv_;
  std::thread thread_;
  std::atomic<std::uint64_t> saves_{0}, failures_{0};
  mutable std::mutex err_m_;
  std::string last_error_;
  LatencyHistogram durations_;  // under err_m_
  std::uint64_t late_ = 0;
  std::int64_t lateness_max_ = 0;
  std::atomic<bool> realtime_{false};
};

}  // namespace deltaplc::runtime
