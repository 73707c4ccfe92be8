// Wire format of the link between the chair's main controller and its peers (the
// sub-controller, a host, or the twin in HIL mode): a fixed header, a typed payload and an
// HMAC-SHA512-256 tag (libsodium crypto_auth) over both. Nothing is parsed before the tag
// has been verified.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace wheeltwin::runtime {

/// Version byte of the frames this code writes and accepts.
inline constexpr std::uint8_t kFrameVersion = 1;
/// Header bytes: version, type, key id, payload length, reserved, session, sequence, time.
inline constexpr std::size_t kHeaderBytes = 32;
/// Tag bytes (crypto_auth_BYTES).
inline constexpr std::size_t kMacBytes = 32;
/// Largest payload a frame may carry [bytes].
inline constexpr std::size_t kMaxPayloadBytes = 192;
/// Largest datagram a valid frame occupies [bytes].
inline constexpr std::size_t kMaxFrameBytes = kHeaderBytes + kMaxPayloadBytes + kMacBytes;
/// Key bytes (crypto_auth_KEYBYTES).
inline constexpr std::size_t kKeyBytes = 32;

/// A 256-bit link key shared by both ends.
using LinkKey = std::array<unsigned char, kKeyBytes>;

/// What a frame carries. Hello and HelloAck belong to the session handshake (link_session.hpp).
enum class FrameType : std::uint8_t {
  kHello = 1,      ///< Challenge: "prove your session is live", payload HelloPayload.
  kHelloAck = 2,   ///< Answer to a challenge, payload HelloPayload with the same nonce.
  kCommand = 3,    ///< Host -> chair motion command, payload CommandPayload.
  kTelemetry = 4,  ///< Chair -> host state, payload TelemetryPayload.
  kSensors = 5,    ///< Sub-controller -> main controller sensor sample, payload SensorPayload.
  kActuation = 6,  ///< Main controller -> sub-controller PWM and power, payload ActuationPayload.
  kReference = 7,  ///< Host -> chair reference-trajectory samples, payload ReferencePayload.
};

/// True for the types above.
constexpr bool is_known_type(std::uint8_t t) noexcept {
  return t >= static_cast<std::uint8_t>(FrameType::kHello) &&
         t <= static_cast<std::uint8_t>(FrameType::kReference);
}

/// The authenticated header of a frame.
struct FrameHeader {
  std::uint8_t version = kFrameVersion;
  FrameType type = FrameType::kHello;
  std::uint16_t key_id = 0;         ///< Which shared key the tag was made with.
  std::uint16_t payload_bytes = 0;  ///< Length of the payload that follows the header.
  std::uint64_t session_id = 0;     ///< Random per boot of the sender.
  std::uint64_t seq = 0;            ///< Strictly increasing within a session.
  std::int64_t send_time_ns = 0;    ///< Sender's monotonic clock at sending [ns].
};

/// A verified frame: header and a copy of the payload, in fixed storage.
struct Frame {
  FrameHeader header{};
  std::array<std::uint8_t, kMaxPayloadBytes> payload{};
  std::span<const std::uint8_t> payload_view() const noexcept {
    return {payload.data(), header.payload_bytes};
  }
};

/// Why a datagram was not turned into a Frame.
enum class ParseStatus : int {
  kOk = 0,
  kTooShort,     ///< Shorter than header plus tag.
  kTooLong,      ///< Longer than kMaxFrameBytes.
  kBadMac,       ///< The tag does not verify with the key: nothing else was read.
  kBadVersion,   ///< Authentic, but a version this code does not speak.
  kBadKeyId,     ///< Authentic, but another key id than expected.
  kBadLength,    ///< Payload length field disagrees with the datagram length.
  kBadType,      ///< Unknown frame type.
  kBadReserved,  ///< Reserved header bytes are not zero.
};

/// Short name of a parse status ("ok", "bad_mac", ...).
const char* to_string(ParseStatus s) noexcept;

/// Writes header, payload and tag into out. Returns the frame length in bytes, or 0 when
/// the payload exceeds kMaxPayloadBytes or out is too small. Never allocates.
std::size_t encode_frame(const LinkKey& key, const FrameHeader& header,
                         std::span<const std::uint8_t> payload,
                         std::span<std::uint8_t> out) noexcept;

/// Verifies the tag of bytes with key (constant time), then parses the header and copies the
/// payload into out. expected_key_id must match the header's key id. Never allocates; out is
/// written only on kOk.
ParseStatus verify_and_parse(const LinkKey& key, std::uint16_t expected_key_id,
                             std::span<const std::uint8_t> bytes, Frame* out) noexcept;

/// Calls sodium_init() once; returns false when libsodium cannot be initialised.
bool ensure_sodium() noexcept;

}  // namespace wheeltwin::runtime
