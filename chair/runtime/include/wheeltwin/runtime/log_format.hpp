// The flight-log format (docs/log-format.md): a versioned, self-describing binary file of
// a header (metadata text entries and a channel table, with its own CRC-32) followed by
// framed records, each with a sync word, a length, a kind, a sequence number, a payload and
// a CRC-32. Everything is little-endian. This header holds the constants and the encoding
// helpers shared by the writer and the reader (byte_io.hpp: the little-endian loads and
// stores); it depends on nothing but the standard library.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "wheeltwin/runtime/byte_io.hpp"

namespace wheeltwin::runtime::flightlog {

/// The first 8 bytes of every log file.
inline constexpr std::array<char, 8> kMagic = {'W', 'T', 'F', 'L', 'I', 'G', 'H', 'T'};
/// The format version this code writes and reads.
inline constexpr std::uint16_t kFormatVersion = 1;
/// The sync word that starts every record: the bytes "WTRC".
inline constexpr std::uint32_t kRecordSync = 0x43525457u;
/// Bytes of a record around its payload: sync, length, kind, sequence, then the CRC.
inline constexpr std::size_t kRecordOverhead = 4 + 4 + 1 + 8 + 4;
/// Largest header the reader accepts [bytes] (the config text lives in it).
inline constexpr std::uint32_t kMaxHeaderBytes = 16u << 20;

/// Kinds of record.
enum class RecordKind : std::uint8_t {
  kData = 1,  ///< One period: the channel values in table order.
  kLost = 2,  ///< u64 total of records dropped by the writer so far (ring full).
  kEnd = 3,   ///< Clean close: u64 records written, u64 records lost.
};

/// Storage type of a channel value.
enum class ChannelType : std::uint8_t {
  kU8 = 1,
  kI32 = 2,
  kU32 = 3,
  kU64 = 4,
  kF32 = 5,
  kF64 = 6,
};

/// Bytes of one value of type t (0 for an unknown code).
std::size_t type_size(ChannelType t) noexcept;
/// "u8", "i32", "u32", "u64", "f32", "f64" ("?" for an unknown code).
const char* type_name(ChannelType t) noexcept;
/// True when code is one of ChannelType's values.
bool valid_type(std::uint8_t code) noexcept;

/// Stores value as type t at p (type_size(t) bytes, little-endian; integers rounded toward
/// zero and clamped to the type's range, NaN stored as 0).
void put_value(ChannelType t, double value, std::uint8_t* p) noexcept;
/// Reads a value of type t at p.
double get_value(ChannelType t, const std::uint8_t* p) noexcept;

/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, initial and final XOR 0xFFFFFFFF)
/// of n bytes, continuing from crc (0 for a fresh checksum).
std::uint32_t crc32(const void* data, std::size_t n, std::uint32_t crc = 0) noexcept;

/// The UTC time now, formatted by strftime format.
std::string utc_time(const char* format);

/// Frames one record into out (kRecordOverhead + payload_bytes bytes): sync, body length,
/// kind, seq, payload, CRC-32 of the length and body.
void frame_record(RecordKind kind, std::uint64_t seq, const std::uint8_t* payload,
                  std::size_t payload_bytes, std::uint8_t* out) noexcept;

}  // namespace wheeltwin::runtime::flightlog
