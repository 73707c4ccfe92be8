// libFuzzer target: the flight-log reader (docs/log-format.md) and what `wheeltwin log info`
// and `log export` compute from its result. Any input must either parse or throw LogError
// naming the file; a parsed log must be self-consistent. The input is read twice: as given,
// and with its header CRC and every record CRC made to match, so that mutations reach the
// channel table and the records behind the checksums.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "wheeltwin/runtime/log_format.hpp"
#include "wheeltwin/runtime/log_reader.hpp"
#include "wheeltwin/runtime/log_summary.hpp"
#include "wheeltwin/runtime/log_writer.hpp"

namespace {

namespace fl = wheeltwin::runtime::flightlog;
namespace rt = wheeltwin::runtime;

// parses bytes and checks what the reader promises; false when the header was refused
bool check(const std::vector<std::uint8_t>& bytes, fl::LogData* out) {
  try {
    fl::LogData d = fl::parse_log(bytes, "fuzz.wtlog");
    if (d.values.size() != d.records() * d.channels.size()) std::abort();
    if (d.header_bytes > bytes.size() || d.file_bytes != bytes.size()) std::abort();
    if (d.trailing_bytes > bytes.size() - d.header_bytes) std::abort();
    if (d.crc_errors != d.problems.size()) std::abort();
    (void)fl::summarize(d);
    std::ostringstream csv;
    fl::write_csv(d, csv);
    *out = std::move(d);
    return true;
  } catch (const fl::LogError& e) {
    if (std::string(e.what()).rfind("fuzz.wtlog: ", 0) != 0) std::abort();
    return false;
  }
}

// the bytes with a header CRC that matches, when the header length fits
std::vector<std::uint8_t> with_header_crc(std::vector<std::uint8_t> b) {
  if (b.size() < 16) return b;
  const std::uint32_t h = rt::get_u32(b.data() + 12);
  if (h < 28 || h > b.size()) return b;
  rt::put_u32(b.data() + h - 4, fl::crc32(b.data(), h - 4));
  return b;
}

// every record-shaped place (sync word, a length of one of the kinds) given a matching CRC
void fix_record_crcs(std::vector<std::uint8_t>& b, std::size_t from, std::size_t payload) {
  std::size_t o = from;
  while (o + 12 <= b.size()) {
    const std::size_t body = rt::get_u32(b.data() + o + 4);
    const bool shaped = rt::get_u32(b.data() + o) == fl::kRecordSync &&
                        (body == 9 + payload || body == 17 || body == 25) &&
                        o + 8 + body + 4 <= b.size();
    if (!shaped) {
      ++o;
      continue;
    }
    rt::put_u32(b.data() + o + 8 + body, fl::crc32(b.data() + o + 4, 4 + body));
    o += 8 + body + 4;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  fl::LogData d;
  (void)check(bytes, &d);

  std::vector<std::uint8_t> repaired = with_header_crc(bytes);
  fl::LogData header;
  const std::uint32_t h = size >= 16 ? rt::get_u32(repaired.data() + 12) : 0;
  if (h >= 28 && h <= size &&
      check(std::vector<std::uint8_t>(repaired.begin(), repaired.begin() + h), &header)) {
    fix_record_crcs(repaired, h, fl::payload_bytes(header.channels));
    if (!check(repaired, &d)) std::abort();  // the header read alone must read with records
  }
  return 0;
}
