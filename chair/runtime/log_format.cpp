#include "wheeltwin/runtime/log_format.hpp"

#include <cmath>
#include <ctime>
#include <limits>

namespace wheeltwin::runtime::flightlog {
namespace {

// the table of the reflected IEEE polynomial, built once at compile time
constexpr std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}
constexpr std::array<std::uint32_t, 256> kCrcTable = make_crc_table();

// value rounded toward zero and clamped to [lo, hi]; NaN gives 0
template <typename T>
T to_integer(double v) noexcept {
  if (std::isnan(v)) return 0;
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  if (v <= lo) return std::numeric_limits<T>::min();
  if (v >= hi) return std::numeric_limits<T>::max();
  return static_cast<T>(v);
}

}  // namespace

std::size_t type_size(ChannelType t) noexcept {
  switch (t) {
    case ChannelType::kU8:
      return 1;
    case ChannelType::kI32:
    case ChannelType::kU32:
    case ChannelType::kF32:
      return 4;
    case ChannelType::kU64:
    case ChannelType::kF64:
      return 8;
  }
  return 0;
}

const char* type_name(ChannelType t) noexcept {
  switch (t) {
    case ChannelType::kU8:
      return "u8";
    case ChannelType::kI32:
      return "i32";
    case ChannelType::kU32:
      return "u32";
    case ChannelType::kU64:
      return "u64";
    case ChannelType::kF32:
      return "f32";
    case ChannelType::kF64:
      return "f64";
  }
  return "?";
}

bool valid_type(std::uint8_t code) noexcept {
  return code >= 1 && code <= 6;
}

void put_value(ChannelType t, double value, std::uint8_t* p) noexcept {
  switch (t) {
    case ChannelType::kU8:
      p[0] = to_integer<std::uint8_t>(value);
      return;
    case ChannelType::kI32:
      put_u32(p, static_cast<std::uint32_t>(to_integer<std::int32_t>(value)));
      return;
    case ChannelType::kU32:
      put_u32(p, to_integer<std::uint32_t>(value));
      return;
    case ChannelType::kU64:
      put_u64(p, to_integer<std::uint64_t>(value));
      return;
    case ChannelType::kF32: {
      const float f = static_cast<float>(value);
      std::uint32_t bits = 0;
      std::memcpy(&bits, &f, 4);
      put_u32(p, bits);
      return;
    }
    case ChannelType::kF64: {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &value, 8);
      put_u64(p, bits);
      return;
    }
  }
}

double get_value(ChannelType t, const std::uint8_t* p) noexcept {
  switch (t) {
    case ChannelType::kU8:
      return p[0];
    case ChannelType::kI32:
      return static_cast<std::int32_t>(get_u32(p));
    case ChannelType::kU32:
      return get_u32(p);
    case ChannelType::kU64:
      return static_cast<double>(get_u64(p));
    case ChannelType::kF32: {
      const std::uint32_t bits = get_u32(p);
      float f = 0;
      std::memcpy(&f, &bits, 4);
      return f;
    }
    case ChannelType::kF64: {
      const std::uint64_t bits = get_u64(p);
      double d = 0;
      std::memcpy(&d, &bits, 8);
      return d;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::uint32_t crc32(const void* data, std::size_t n, std::uint32_t crc) noexcept {
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::uint32_t c = crc ^ 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) c = kCrcTable[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::string utc_time(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

void frame_record(RecordKind kind, std::uint64_t seq, const std::uint8_t* payload,
                  std::size_t payload_bytes, std::uint8_t* out) noexcept {
  const std::uint32_t body = static_cast<std::uint32_t>(1 + 8 + payload_bytes);
  put_u32(out, kRecordSync);
  put_u32(out + 4, body);
  out[8] = static_cast<std::uint8_t>(kind);
  put_u64(out + 9, seq);
  if (payload_bytes > 0) std::memcpy(out + 17, payload, payload_bytes);
  put_u32(out + 8 + body, crc32(out + 4, 4 + body));
}

}  // namespace wheeltwin::runtime::flightlog
