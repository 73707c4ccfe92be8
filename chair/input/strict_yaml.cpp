#include "wheeltwin/input/strict_yaml.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cstdio>
#include <map>
#include <sstream>

namespace wheeltwin::input {
namespace {

std::string hex_byte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", c);
  return buf;
}

// the 1-based line and column of a byte offset
std::pair<int, int> position(std::string_view text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

int line_of(const YAML::Mark& m) {
  return m.line >= 0 ? m.line + 1 : 1;
}
int column_of(const YAML::Mark& m) {
  return m.column >= 0 ? m.column + 1 : 1;
}

// walks every node: duplicate keys, and a bound on the nodes reached through aliases
class Walker {
 public:
  Walker(std::vector<input::Issue>& problems, const std::string& file)
      : problems_(problems), file_(file) {}

  void walk(const YAML::Node& node, const std::string& path) {
    if (too_large_) return;
    if (++nodes_ > kMaxYamlNodes) {
      too_large_ = true;
      add(node.Mark(), path.empty() ? "<document>" : path,
          "expands (aliases included) to more than " + std::to_string(kMaxYamlNodes) + " nodes");
      return;
    }
    if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        walk(node[i], path + "[" + std::to_string(i) + "]");
      }
    } else if (node.IsMap()) {
      std::map<std::string, YAML::Mark> seen;
      for (const auto& kv : node) {
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "<key>";
        const std::string at = join(path, key);
        if (!kv.first.IsScalar()) {
          add(kv.first.Mark(), at, "a key must be a plain scalar, not a mapping or list");
        } else if (const auto it = seen.find(key); it != seen.end()) {
          add(kv.first.Mark(), at,
              "duplicate key (first given at line " + std::to_string(line_of(it->second)) + ")");
        } else {
          seen.emplace(key, kv.first.Mark());
        }
        walk(kv.second, at);
      }
    }
  }

 private:
  void add(const YAML::Mark& m, const std::string& path, const std::string& rule) {
    problems_.push_back({file_, line_of(m), column_of(m), path, "", rule});
  }

  std::vector<input::Issue>& problems_;
  const std::string& file_;
  std::size_t nodes_ = 0;
  bool too_large_ = false;
};

// events of a document dropped, the start of the last one kept: counts documents without
// building them
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& m) override { start = m; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  YAML::Mark start;
};

// the 1-based line of the n-th document marker "---" at the start of a line (n from 0)
int marker_line(std::string_view text, int n) {
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((i == 0 || text[i - 1] == '\n') && text.substr(i, 3) == "---" && n-- == 0) return line;
    if (text[i] == '\n') ++line;
  }
  return line;
}

}  // namespace

std::optional<std::string> text_problem(std::string_view text, std::size_t* offset) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    if (offset) *offset = i;
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
        return "control character " + hex_byte(c) + " (YAML text must be printable)";
      }
      ++i;
      continue;
    }
    // a multi-byte sequence: its length, its lowest code point, each continuation byte
    std::size_t len = 0;
    char32_t cp = 0, min = 0;
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2, cp = c & 0x1F, min = 0x80;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3, cp = c & 0x0F, min = 0x800;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4, cp = c & 0x07, min = 0x10000;
    } else {
      return "invalid UTF-8 byte " + hex_byte(c);
    }
    if (i + len > n) return "invalid UTF-8: truncated sequence at byte " + hex_byte(c);
    for (std::size_t k = 1; k < len; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return "invalid UTF-8 byte " + hex_byte(s[i + k]);
      cp = (cp << 6) | (s[i + k] & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
      return "invalid UTF-8 sequence starting with byte " + hex_byte(c);
    }
    if (cp >= 0x80 && cp <= 0x9F && cp != 0x85) {
      return "control character U+00" + hex_byte(static_cast<unsigned char>(cp)).substr(2) +
             " (YAML text must be printable)";
    }
    i += len;
  }
  return std::nullopt;
}

StrictDocument parse_strict(const std::string& text, const std::string& file) {
  StrictDocument d;
  std::size_t at = 0;
  if (const auto rule = text_problem(text, &at)) {
    const auto [line, column] = position(text, at);
    d.problems.push_back({file, line, column, "<document>", "", *rule});
    return d;
  }
  // the first document, then whether a second one follows: at most two parser calls (yaml-cpp's
  // LoadAll loops for ever on some malformed texts, e.g. " ,xl#")
  YAML::Node root;
  bool second = false;
  try {
    root = YAML::Load(text);
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    if (parser.HandleNextDocument(counter)) second = parser.HandleNextDocument(counter);
  } catch (const YAML::Exception& e) {
    d.problems.push_back({file, line_of(e.mark), column_of(e.mark), "<document>", "",
                          "YAML syntax error: " + e.msg});
    return d;
  }
  if (second) {
    const bool starts_with_marker = text.compare(0, 3, "---") == 0;
    d.problems.push_back({file, marker_line(text, starts_with_marker ? 1 : 0), 1, "<document>", "",
                          "a second YAML document: a file holds exactly one"});
    return d;
  }
  Walker(d.problems, file).walk(root, "");
  if (d.problems.empty()) d.root = root;
  return d;
}

}  // namespace wheeltwin::input
