// Force table and one-shot write queue: filled by OnlineAccess (any thread, serialised by its
// mutex), read by the cycle without locks or allocation.
//   ForceTable: slots guarded by a sequence counter (seqlock); every task applies every slot.
//   WriteQueue: single-producer single-consumer ring drained by the I/O task.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>

#include "deltaplc/runtime/value.hpp"
#include "deltaplc/runtime/variables.hpp"
#include "string_layout.hpp"

namespace deltaplc::runtime::detail {

constexpr std::size_t kValueWords = 32;               // word 0: bits, or the STRING/WSTRING length
constexpr std::size_t kMaxStringValue = (kValueWords - 1) * 8;  // 248 characters
constexpr std::size_t kMaxWStringValue = kMaxStringValue / 2;   // 124 UTF-16 code units
constexpr std::uint32_t kNoVariable = 0xFFFFFFFFu;

struct Encoded {
  std::uint64_t w[kValueWords] = {};
};

// Characters of an encoded STRING/WSTRING (word 0, bounded by what the words hold).
inline std::size_t encoded_length(iec::TypeCode code, std::uint64_t word0) noexcept {
  const std::size_t max = code == iec::TypeCode::WSTRING ? kMaxWStringValue : kMaxStringValue;
  return word0 < max ? static_cast<std::size_t>(word0) : max;
}

inline std::size_t words_used(const Variable& v, std::uint64_t word0) noexcept {
  if (v.code == iec::TypeCode::STRING) return 1 + (encoded_length(v.code, word0) + 7) / 8;
  if (v.code == iec::TypeCode::WSTRING) return 1 + (2 * encoded_length(v.code, word0) + 7) / 8;
  return 1;
}

inline Encoded encode(const Value& value) {
  Encoded e;
  if (value.code() == iec::TypeCode::STRING) {
    const std::size_t n = value.text().size() < kMaxStringValue ? value.text().size() : kMaxStringValue;
    e.w[0] = n;
    std::memcpy(&e.w[1], value.text().data(), n);
  } else if (value.code() == iec::TypeCode::WSTRING) {
    const std::size_t n = encoded_length(iec::TypeCode::WSTRING, value.wtext().size());
    e.w[0] = n;
    std::memcpy(&e.w[1], value.wtext().data(), 2 * n);
  } else {
    e.w[0] = value.bits();
  }
  return e;
}

// The cycle's store: no allocation, no exception.
inline void apply_encoded(const Variable& v, const std::uint64_t* w) noexcept {
  switch (v.code) {
    case iec::TypeCode::STRING: {
      std::size_t n = w[0] < kMaxStringValue ? static_cast<std::size_t>(w[0]) : kMaxStringValue;
      if (n > v.capacity) n = v.capacity;
      string_assign(v.addr, v.capacity, reinterpret_cast<const char*>(w + 1), n);
      break;
    }
    case iec::TypeCode::WSTRING: {
      const std::size_t n = encoded_length(v.code, w[0]);
      wstring_assign(v.addr, v.capacity, w + 1, n < v.capacity ? n : v.capacity);
      break;
    }
    case iec::TypeCode::BOOL: *static_cast<bool*>(v.addr) = w[0] != 0; break;
    default: std::memcpy(v.addr, &w[0], storage_size(v.code)); break;
  }
}

class ForceTable {
 public:
  explicit ForceTable(std::size_t capacity) : slots_(new Slot[capacity]), capacity_(capacity) {}

  // --- online side (one caller at a time)
  // Sets or replaces the force of `var`; false when every slot is taken.
  bool set(std::uint32_t var, const Encoded& e, std::size_t nwords) noexcept {
    std::size_t slot = find(var);
    if (slot == capacity_) {
      for (std::size_t i = 0; i < capacity_; ++i)
        if (slots_[i].var.load(std::memory_order_relaxed) == kNoVariable) {
          slot = i;
          break;
        }
      if (slot == capacity_) return false;
    }
    Slot& s = slots_[slot];
    begin_write(s);
    s.var.store(var, std::memory_order_relaxed);
    for (std::size_t k = 0; k < nwords; ++k) s.w[k].store(e.w[k], std::memory_order_relaxed);
    end_write(s);
    std::size_t hw = high_water_.load(std::memory_order_relaxed);
    if (slot + 1 > hw) high_water_.store(slot + 1, std::memory_order_release);
    return true;
  }
  bool clear(std::uint32_t var) noexcept {
    const std::size_t slot = find(var);
    if (slot == capacity_) return false;
    Slot& s = slots_[slot];
    begin_write(s);
    s.var.store(kNoVariable, std::memory_order_relaxed);
    end_write(s);
    return true;
  }
  void clear_all() noexcept {
    for (std::size_t i = 0; i < capacity_; ++i)
      if (slots_[i].var.load(std::memory_order_relaxed) != kNoVariable) {
        begin_write(slots_[i]);
        slots_[i].var.store(kNoVariable, std::memory_order_relaxed);
        end_write(slots_[i]);
      }
  }
  // The slot of `var`, or capacity() when not forced. Online side only.
  std::size_t find(std::uint32_t var) const noexcept {
    for (std::size_t i = 0; i < capacity_; ++i)
      if (slots_[i].var.load(std::memory_order_relaxed) == var) return i;
    return capacity_;
  }
  std::size_t capacity() const noexcept { return capacity_; }
  std::uint32_t slot_var(std::size_t i) const noexcept { return slots_[i].var.load(std::memory_order_relaxed); }
  void slot_value(std::size_t i, Encoded& e) const noexcept {  // online side: it is the only writer
    for (std::size_t k = 0; k < kValueWords; ++k) e.w[k] = slots_[i].w[k].load(std::memory_order_relaxed);
  }

  // --- cycle side (any task thread)
  void apply(const VariableTable& vars) const noexcept {
    const std::size_t hw = high_water_.load(std::memory_order_acquire);
    for (std::size_t i = 0; i < hw; ++i) {
      const Slot& s = slots_[i];
      const std::uint32_t s1 = s.seq.load(std::memory_order_acquire);
      if (s1 & 1u) continue;  // being written: the next application point takes it
      const std::uint32_t var = s.var.load(std::memory_order_relaxed);
      if (var == kNoVariable || var >= vars.size()) continue;
      const Variable& v = vars[var];
      std::uint64_t w[kValueWords];
      w[0] = s.w[0].load(std::memory_order_relaxed);
      const std::size_t n = words_used(v, w[0]);
      for (std::size_t k = 1; k < n; ++k) w[k] = s.w[k].load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      if (s.seq.load(std::memory_order_relaxed) != s1) continue;
      apply_encoded(v, w);
    }
  }

 private:
  struct Slot {
    std::atomic<std::uint32_t> seq{0};
    std::atomic<std::uint32_t> var{kNoVariable};
    std::atomic<std::uint64_t> w[kValueWords] = {};
  };
  static void begin_write(Slot& s) noexcept {
    s.seq.store(s.seq.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
  }
  static void end_write(Slot& s) noexcept {
    s.seq.store(s.seq.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }

  std::unique_ptr<Slot[]> slots_;
  std::size_t capacity_;
  std::atomic<std::size_t> high_water_{0};
};

class WriteQueue {
 public:
  explicit WriteQueue(std::size_t capacity) : ring_(new Entry[capacity + 1]), size_(capacity + 1) {}

  // Producer (one caller at a time). False when full.
  bool push(std::uint32_t var, const Encoded& e) noexcept {
    const std::size_t h = head_.load(std::memory_order_relaxed);
    const std::size_t next = (h + 1) % size_;
    if (next == tail_.load(std::memory_order_acquire)) return false;
    ring_[h].var = var;
    ring_[h].value = e;
    head_.store(next, std::memory_order_release);
    return true;
  }
  // Consumer (the I/O task).
  void drain(const VariableTable& vars) noexcept {
    std::size_t t = tail_.load(std::memory_order_relaxed);
    const std::size_t h = head_.load(std::memory_order_acquire);
    while (t != h) {
      if (ring_[t].var < vars.size()) apply_encoded(vars[ring_[t].var], ring_[t].value.w);
      t = (t + 1) % size_;
    }
    tail_.store(t, std::memory_order_release);
  }
  std::size_t pending() const noexcept {
    const std::size_t h = head_.load(std::memory_order_acquire), t = tail_.load(std::memory_order_acquire);
    return (h + size_ - t) % size_;
  }

 private:
  struct Entry {
    std::uint32_t var = kNoVariable;
    Encoded value;
  };
  std::unique_ptr<Entry[]> ring_;
  std::size_t size_;
  std::atomic<std::size_t> head_{0}, tail_{0};
};

}  // namespace deltaplc::runtime::detail
