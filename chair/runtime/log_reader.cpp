#include "wheeltwin/runtime/log_reader.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>

namespace wheeltwin::runtime::flightlog {
namespace {

// bounds-checked reading of the header
class Cursor {
 public:
  Cursor(std::span<const std::uint8_t> b, std::size_t end, const std::string& name)
      : b_(b), end_(end), name_(name) {}
  const std::uint8_t* take(std::size_t n, const char* what) {
    if (pos_ + n > end_) {
      throw LogError(name_ + ": offset " + std::to_string(pos_) + ": header field '" + what +
                     "' runs past the header's end (damaged header)");
    }
    const std::uint8_t* p = b_.data() + pos_;
    pos_ += n;
    return p;
  }
  std::uint8_t u8(const char* w) { return *take(1, w); }
  std::uint16_t u16(const char* w) { return get_u16(take(2, w)); }
  std::uint32_t u32(const char* w) { return get_u32(take(4, w)); }
  std::string text(std::size_t n, const char* w) {
    const auto* p = take(n, w);
    return std::string(reinterpret_cast<const char*>(p), n);
  }
  std::size_t pos() const { return pos_; }
  void seek(std::size_t p) { pos_ = p; }

 private:
  std::span<const std::uint8_t> b_;
  std::size_t end_;
  const std::string& name_;
  std::size_t pos_ = 0;
};

// the header: magic, version, length, CRC, metadata and the channel table
void parse_header(std::span<const std::uint8_t> b, const std::string& name, LogData* out) {
  const std::string at = name + ": ";
  const std::size_t n_magic = std::min(b.size(), kMagic.size());
  if (!std::equal(kMagic.begin(), kMagic.begin() + static_cast<std::ptrdiff_t>(n_magic),
                  reinterpret_cast<const char*>(b.data()))) {
    throw LogError(at + "not a wheeltwin flight log (the file does not start with WTFLIGHT)");
  }
  if (b.size() < 16) {
    throw LogError(at + "truncated header (" + std::to_string(b.size()) +
                   " bytes; a log starts with 16 bytes of magic, version and header length)");
  }
  out->version = get_u16(b.data() + 8);
  if (out->version != kFormatVersion) {
    throw LogError(at + "format version " + std::to_string(out->version) +
                   "; this build reads version " + std::to_string(kFormatVersion));
  }
  const std::uint32_t hbytes = get_u32(b.data() + 12);
  if (hbytes < 28 || hbytes > kMaxHeaderBytes) {
    throw LogError(at + "header length " + std::to_string(hbytes) + " is out of range [28, " +
                   std::to_string(kMaxHeaderBytes) + "] (damaged header)");
  }
  if (b.size() < hbytes) {
    throw LogError(at + "truncated header (" + std::to_string(b.size()) + " of " +
                   std::to_string(hbytes) + " bytes)");
  }
  const std::uint32_t crc = get_u32(b.data() + hbytes - 4);
  if (crc32(b.data(), hbytes - 4) != crc) {
    throw LogError(at +
                   "header CRC-32 mismatch (damaged header; the channel table cannot be "
                   "trusted)");
  }
  out->header_bytes = hbytes;
  Cursor c(b, hbytes - 4, name);
  c.seek(16);
  const std::uint32_t n_meta = c.u32("metadata count");
  for (std::uint32_t i = 0; i < n_meta; ++i) {
    LogMeta m;
    m.key = c.text(c.u16("key length"), "key");
    m.value = c.text(c.u32("value length"), "value");
    out->meta.push_back(std::move(m));
  }
  const std::uint32_t n_ch = c.u32("channel count");
  for (std::uint32_t i = 0; i < n_ch; ++i) {
    const std::uint8_t type = c.u8("channel type");
    if (!valid_type(type)) {
      throw LogError(at + "channel " + std::to_string(i) + ": unknown type code " +
                     std::to_string(type));
    }
    ChannelSpec s;
    s.type = static_cast<ChannelType>(type);
    s.name = c.text(c.u8("name length"), "channel name");
    s.unit = c.text(c.u8("unit length"), "channel unit");
    out->channels.push_back(std::move(s));
  }
  const std::uint32_t payload = c.u32("payload bytes");
  if (payload != payload_bytes(out->channels)) {
    throw LogError(at + "the header's payload size " + std::to_string(payload) +
                   " does not match its channel table (" +
                   std::to_string(payload_bytes(out->channels)) + " bytes)");
  }
  if (c.pos() != hbytes - 4) throw LogError(at + "extra bytes in the header");
}

// the body length a record of each kind has; 0 for an unknown kind
std::size_t body_for(std::uint8_t kind, std::size_t payload) {
  switch (static_cast<RecordKind>(kind)) {
    case RecordKind::kData:
      return 9 + payload;
    case RecordKind::kLost:
      return 9 + 8;
    case RecordKind::kEnd:
      return 9 + 16;
  }
  return 0;
}

// the record at offset o: 1 whole and valid, 0 cut by the end of the file, -1 damaged
int check_record(std::span<const std::uint8_t> b, std::size_t o, std::size_t payload) {
  const std::size_t left = b.size() - o;
  std::uint8_t sync[4];
  put_u32(sync, kRecordSync);
  for (std::size_t i = 0; i < 4 && i < left; ++i) {
    if (b[o + i] != sync[i]) return -1;
  }
  if (left < 8) return 0;
  const std::uint32_t body = get_u32(b.data() + o + 4);
  if (body != 9 + payload && body != 17 && body != 25) return -1;
  if (left >= 9 && body_for(b[o + 8], payload) != body) return -1;
  if (left < 8 + static_cast<std::size_t>(body) + 4) return 0;
  const std::uint32_t crc = get_u32(b.data() + o + 8 + body);
  return crc32(b.data() + o + 4, 4 + body) == crc ? 1 : -1;
}

}  // namespace

int LogData::channel(std::string_view n) const noexcept {
  for (std::size_t i = 0; i < channels.size(); ++i) {
    if (channels[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

std::string LogData::meta_value(std::string_view key, const std::string& fallback) const {
  for (const LogMeta& m : meta) {
    if (m.key == key) return m.value;
  }
  return fallback;
}

LogData parse_log(std::span<const std::uint8_t> b, const std::string& name) {
  LogData out;
  out.file_bytes = b.size();
  parse_header(b, name, &out);
  const std::size_t payload = payload_bytes(out.channels);
  const std::size_t n_ch = out.channels.size();
  out.values.reserve(((b.size() - out.header_bytes) / (kRecordOverhead + payload) + 1) * n_ch);

  std::size_t o = out.header_bytes;
  bool have_seq = false;
  std::uint64_t last_seq = 0;
  while (o < b.size()) {
    const int state = check_record(b, o, payload);
    if (state == 0) {
      out.trailing_bytes = b.size() - o;
      break;
    }
    if (state < 0) {
      // a damaged record: report it and resume at the next record that checks out
      ++out.crc_errors;
      std::size_t next = o + 1;
      while (next < b.size() && check_record(b, next, payload) < 0) ++next;
      out.problems.push_back("offset " + std::to_string(o) + ": damaged record (" +
                             std::to_string(next - o) + " bytes skipped" +
                             (have_seq ? ", after seq " + std::to_string(last_seq) : "") + ")");
      o = next;
      continue;
    }
    const std::uint32_t body = get_u32(b.data() + o + 4);
    const std::uint8_t kind = b[o + 8];
    const std::uint64_t seq = get_u64(b.data() + o + 9);
    const std::uint8_t* p = b.data() + o + 17;
    if (kind == static_cast<std::uint8_t>(RecordKind::kData)) {
      if (have_seq && seq > last_seq + 1) out.seq_gaps += seq - last_seq - 1;
      have_seq = true;
      last_seq = seq;
      out.seq.push_back(seq);
      for (const ChannelSpec& c : out.channels) {
        out.values.push_back(get_value(c.type, p));
        p += type_size(c.type);
      }
    } else if (kind == static_cast<std::uint8_t>(RecordKind::kLost)) {
      out.lost_reported = std::max(out.lost_reported, get_u64(p));
    } else {
      out.lost_reported = std::max(out.lost_reported, get_u64(p + 8));
      out.clean_end = true;
    }
    o += 8 + body + 4;
  }
  return out;
}

LogData read_log(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw LogError(path + ": cannot be read");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)),
                                        std::istreambuf_iterator<char>());
  return parse_log(bytes, path);
}

}  // namespace wheeltwin::runtime::flightlog
