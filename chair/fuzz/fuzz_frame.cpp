// libFuzzer target: the link's packet parser. Every input is offered twice: as received
// (the tag check must reject it, and nothing may crash), and with a valid tag appended, so
// that the header and payload parsers behind the tag, and the session, are exercised too.
#include <sodium.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "wheeltwin/runtime/frame.hpp"
#include "wheeltwin/runtime/link_session.hpp"
#include "wheeltwin/runtime/payloads.hpp"

using namespace wheeltwin::runtime;

namespace {

LinkKey fuzz_key() {
  LinkKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<unsigned char>(i * 13 + 5);
  return k;
}

void decode_all(const Frame& f) {
  HelloPayload h;
  CommandPayload c;
  TelemetryPayload t;
  SensorPayload s;
  ActuationPayload a;
  (void)decode_payload(f, &h);
  (void)decode_payload(f, &c);
  (void)decode_payload(f, &t);
  (void)decode_payload(f, &s);
  (void)decode_payload(f, &a);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const LinkKey key = fuzz_key();
  static LinkSession session(key, SessionConfig{}, 1);
  Frame f;

  // as received: random bytes must not verify (a hit would mean a forged tag)
  if (size >= kMacBytes && verify_and_parse(key, 1, {data, size}, &f) == ParseStatus::kOk) {
    std::abort();
  }

  // with a valid tag: the parser behind the MAC, the payload decoders and the session
  if (size <= kMaxFrameBytes) {
    std::vector<std::uint8_t> tagged(data, data + size);
    tagged.resize(size + kMacBytes);
    crypto_auth(tagged.data() + size, tagged.data(), size, key.data());
    if (verify_and_parse(key, 1, tagged, &f) == ParseStatus::kOk) decode_all(f);
    std::array<std::uint8_t, kMaxFrameBytes> reply{};
    std::size_t n = 0;
    (void)session.open(tagged, static_cast<std::int64_t>(size) * 1000, &f, reply, &n);
  }
  return 0;
}
