// deltaplc::canopen — an object dictionary for a CANopen server (the drive simulator's nodes):
// entries by (index, sub-index) with a size, access rights, a range and optional hooks. The SDO
// server and the PDO layer read and write it; hooks return an SDO abort code (0 = accepted).
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace deltaplc::canopen {

enum class Access : std::uint8_t { ro, wo, rw, constant };

struct OdEntry {
  std::string name;
  std::uint16_t data_type = 0;  ///< CiA 301 data type index (0x0005 U8, 0x0006 U16, 0x0007 U32, 0x0002 I8, 0x0003 I16, 0x0004 I32)
  std::size_t size = 0;         ///< bytes
  Access access = Access::rw;
  bool pdo_mappable = false;
  bool is_signed = false;
  std::int64_t min = 0, max = 0;  ///< range of an integer (min > max: unchecked)
  std::vector<std::uint8_t> value;  ///< little-endian
  /// Called before a write with the new bytes; return an abort code to refuse it.
  std::function<std::uint32_t(const std::vector<std::uint8_t>&)> on_write;
  /// Called after a successful write.
  std::function<void()> after_write;
  /// Called before a read (refresh the value); return an abort code to refuse it.
  std::function<std::uint32_t()> on_read;
};

class ObjectDictionary {
 public:
  /// Add an integer entry (size 1, 2 or 4 bytes) with its initial value.
  OdEntry& add(std::uint16_t index, std::uint8_t sub, std::string name, std::uint16_t data_type, Access access,
               std::int64_t initial, bool pdo_mappable = false);
  OdEntry* find(std::uint16_t index, std::uint8_t sub);
  const OdEntry* find(std::uint16_t index, std::uint8_t sub) const;
  bool has_index(std::uint16_t index) const;

  /// SDO-side access: checks existence, access, length and range; returns an abort code or 0.
  std::uint32_t read(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t>& out);
  std::uint32_t write(std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& data);

  /// Local access (the device itself), no checks but existence; integers sign-extended.
  std::int64_t get(std::uint16_t index, std::uint8_t sub) const;
  void set(std::uint16_t index, std::uint8_t sub, std::int64_t v);

  const std::map<std::uint32_t, OdEntry>& entries() const { return e_; }

 private:
  static std::uint32_t key(std::uint16_t i, std::uint8_t s) { return (static_cast<std::uint32_t>(i) << 8) | s; }
  std::map<std::uint32_t, OdEntry> e_;
};

/// Size in bytes of a CiA 301 integer data type (0 if not one).
[[nodiscard]] std::size_t data_type_size(std::uint16_t data_type);
[[nodiscard]] bool data_type_signed(std::uint16_t data_type);

inline std::int64_t decode_le(const std::uint8_t* p, std::size_t n, bool is_signed) {
  if (n > 8) n = 8;  // a longer (domain, string) value: its first 8 bytes; a shift by 64 is undefined
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  if (is_signed && n < 8 && n > 0 && (v >> (8 * n - 1)) & 1u) v |= ~std::uint64_t{0} << (8 * n);
  return static_cast<std::int64_t>(v);
}
inline void encode_le(std::uint8_t* p, std::size_t n, std::int64_t v) {
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(static_cast<std::uint64_t>(v) >> (8 * i));
}

}  // namespace deltaplc::canopen
