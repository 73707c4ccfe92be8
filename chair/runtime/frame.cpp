#include "wheeltwin/runtime/frame.hpp"

#include <sodium.h>

#include "wheeltwin/runtime/byte_io.hpp"

namespace wheeltwin::runtime {

static_assert(kMacBytes == crypto_auth_BYTES);
static_assert(kKeyBytes == crypto_auth_KEYBYTES);

const char* to_string(ParseStatus s) noexcept {
  switch (s) {
    case ParseStatus::kOk:
      return "ok";
    case ParseStatus::kTooShort:
      return "too_short";
    case ParseStatus::kTooLong:
      return "too_long";
    case ParseStatus::kBadMac:
      return "bad_mac";
    case ParseStatus::kBadVersion:
      return "bad_version";
    case ParseStatus::kBadKeyId:
      return "bad_key_id";
    case ParseStatus::kBadLength:
      return "bad_length";
    case ParseStatus::kBadType:
      return "bad_type";
    case ParseStatus::kBadReserved:
      return "bad_reserved";
  }
  return "unknown";
}

bool ensure_sodium() noexcept {
  static const bool ok = sodium_init() >= 0;
  return ok;
}

std::size_t encode_frame(const LinkKey& key, const FrameHeader& header,
                         std::span<const std::uint8_t> payload,
                         std::span<std::uint8_t> out) noexcept {
  const std::size_t n = kHeaderBytes + payload.size() + kMacBytes;
  if (payload.size() > kMaxPayloadBytes || out.size() < n) return 0;

  // header, little-endian, reserved bytes zero
  std::uint8_t* p = out.data();
  p[0] = header.version;
  p[1] = static_cast<std::uint8_t>(header.type);
  put_u16(p + 2, header.key_id);
  put_u16(p + 4, static_cast<std::uint16_t>(payload.size()));
  p[6] = 0;
  p[7] = 0;
  put_u64(p + 8, header.session_id);
  put_u64(p + 16, header.seq);
  put_u64(p + 24, static_cast<std::uint64_t>(header.send_time_ns));

  // payload, then the tag over everything before it
  for (std::size_t i = 0; i < payload.size(); ++i) p[kHeaderBytes + i] = payload[i];
  crypto_auth(p + n - kMacBytes, p, n - kMacBytes, key.data());
  return n;
}

ParseStatus verify_and_parse(const LinkKey& key, std::uint16_t expected_key_id,
                             std::span<const std::uint8_t> bytes, Frame* out) noexcept {
  // the length alone decides whether a tag can be present; then the tag, before any parsing
  if (bytes.size() < kHeaderBytes + kMacBytes) return ParseStatus::kTooShort;
  if (bytes.size() > kMaxFrameBytes) return ParseStatus::kTooLong;
  const std::size_t body = bytes.size() - kMacBytes;
  if (crypto_auth_verify(bytes.data() + body, bytes.data(), body, key.data()) != 0) {
    return ParseStatus::kBadMac;
  }

  // authentic: parse the header
  const std::uint8_t* p = bytes.data();
  if (p[0] != kFrameVersion) return ParseStatus::kBadVersion;
  if (get_u16(p + 2) != expected_key_id) return ParseStatus::kBadKeyId;
  const std::uint16_t payload_bytes = get_u16(p + 4);
  if (kHeaderBytes + payload_bytes != body) return ParseStatus::kBadLength;
  if (!is_known_type(p[1])) return ParseStatus::kBadType;
  if (p[6] != 0 || p[7] != 0) return ParseStatus::kBadReserved;

  out->header.version = p[0];
  out->header.type = static_cast<FrameType>(p[1]);
  out->header.key_id = expected_key_id;
  out->header.payload_bytes = payload_bytes;
  out->header.session_id = get_u64(p + 8);
  out->header.seq = get_u64(p + 16);
  out->header.send_time_ns = static_cast<std::int64_t>(get_u64(p + 24));
  for (std::size_t i = 0; i < payload_bytes; ++i) out->payload[i] = p[kHeaderBytes + i];
  return ParseStatus::kOk;
}

}  // namespace wheeltwin::runtime
