#include "wheeltwin/batch/key_path.hpp"

#include <cctype>
#include <vector>

namespace wheeltwin::batch {
namespace {

// one segment of a key path: a mapping key, optionally followed by sequence indices
struct Segment {
  std::string key;
  std::vector<std::size_t> indices;
};

bool split(const std::string& path, std::vector<Segment>& out) {
  std::size_t i = 0;
  while (i <= path.size()) {
    Segment seg;
    while (i < path.size() && (std::isalnum(static_cast<unsigned char>(path[i])) || path[i] == '_'))
      seg.key += path[i++];
    if (seg.key.empty()) return false;
    while (i < path.size() && path[i] == '[') {
      std::size_t j = i + 1, value = 0;
      if (j >= path.size() || !std::isdigit(static_cast<unsigned char>(path[j]))) return false;
      while (j < path.size() && std::isdigit(static_cast<unsigned char>(path[j])))
        value = value * 10 + static_cast<std::size_t>(path[j++] - '0');
      if (j >= path.size() || path[j] != ']') return false;
      seg.indices.push_back(value);
      i = j + 1;
    }
    out.push_back(std::move(seg));
    if (i == path.size()) return true;
    if (path[i] != '.') return false;
    ++i;
  }
  return false;
}

}  // namespace

bool valid_key_path(const std::string& key_path) {
  std::vector<Segment> segs;
  return split(key_path, segs);
}

std::string set_scalar(YAML::Node root, const std::string& key_path, const std::string& text) {
  std::vector<Segment> segs;
  if (!split(key_path, segs)) return "is not a key path (keys of [A-Za-z0-9_] joined by '.')";
  // walk down, rebinding (reset) rather than assigning, which would overwrite nodes
  YAML::Node node;
  node.reset(root);
  std::string walked;
  for (const Segment& seg : segs) {
    if (node.IsDefined() && !node.IsNull() && !node.IsMap())
      return "cannot be set: " + (walked.empty() ? std::string("the document") : walked) +
             " is not a mapping";
    YAML::Node child = node[seg.key];
    walked += (walked.empty() ? "" : ".") + seg.key;
    for (std::size_t index : seg.indices) {
      if (!child.IsSequence() || index >= child.size())
        return "cannot be set: " + walked + " has no element [" + std::to_string(index) + "]";
      YAML::Node element = child[index];
      child.reset(element);
      walked += '[';
      walked += std::to_string(index);
      walked += ']';
    }
    node.reset(child);
  }
  if (node.IsDefined() && !node.IsNull() && !node.IsScalar())
    return "cannot be swept: it is a mapping or a sequence, not a scalar";
  node = text;
  return {};
}

}  // namespace wheeltwin::batch
