#include "formats/fbx_precheck.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "formats/nesting_depth.h"
#include "formats/text_file.h"
#include "lib/core/error.h"

namespace sinew {
namespace {

// Fails where `parents` (per object, its parents and the lines that connect them) make an object
// its own ancestor, or an ancestor chain longer than kMaxNesting: walked without recursion, each
// object's depth (its longest chain of parents) found once.
void check_connection_depth(
    const std::string& path,
    const std::map<std::string, std::vector<std::pair<std::string, int>>>& parents) {
  std::map<std::string, int> depth;  // -1: on the path being walked
  for (const auto& start : parents) {
    if (depth.count(start.first)) continue;
    std::vector<std::pair<std::string, std::size_t>> path_down{{start.first, 0}};
    depth[start.first] = -1;
    while (!path_down.empty()) {
      auto& [object, next] = path_down.back();
      const auto found = parents.find(object);
      if (found != parents.end() && next < found->second.size()) {
        const auto [parent, line] = found->second[next++];
        const auto known = depth.find(parent);
        if (known != depth.end() && known->second < 0) {
          throw Error({path, line}, "the connections make object " + parent + " its own ancestor");
        }
        if (known == depth.end()) {
          depth[parent] = -1;
          path_down.emplace_back(parent, 0);
          if (static_cast<int>(path_down.size()) > kMaxNesting) {
            throw Error({path, line}, "the connections nest objects deeper than " +
                                          std::to_string(kMaxNesting) + " levels");
          }
        }
        continue;
      }
      int deepest = 0;
      if (found != parents.end()) {
        for (const auto& [parent, line] : found->second)
          deepest = std::max(deepest, depth[parent] + 1);
      }
      if (deepest > kMaxNesting) {
        throw Error(
            {path, found->second.front().second},
            "the connections nest objects deeper than " + std::to_string(kMaxNesting) + " levels");
      }
      depth[object] = deepest;
      path_down.pop_back();
    }
  }
}

// Whether a property of `type` on a Model makes assimp 5.2 abort: it copies a model's properties
// that it did not read into the node's metadata, and ai_asserts (an abort in Debian's build) on
// those of a type its metadata cannot hold (found by fuzz/fbx_animation.cpp).
bool aborts_assimp_on_a_model(const std::string& type) {
  return type == "KTime" || type == "ColorAndAlpha";
}

// The checks on the elements (records) of either encoding, one element at a time: a Model
// property of a type assimp aborts on, and the models (their ids and names) and skin clusters
// with the connections ("C: "OO", child, parent"), which finish() checks: the models' depth
// and cycles (assimp's converter walks the models' tree recursively, so a cycle in it or a
// chain deeper than kMaxNesting overflows its stack) and the bones of each skin.
class ElementChecks {
 public:
  explicit ElementChecks(const std::string& path) : path_(path) {}

  // An element `key` ("P") inside `scopes` (their keys, outermost first: "Objects", "Model",
  // "Properties70"), its quoted values `strings` and its other values `words` (numbers as
  // written), at `line` (0 in a binary file).
  void check(const std::vector<std::string>& scopes, const std::string& key,
             const std::vector<std::string>& strings, const std::vector<std::string>& words,
             int line) {
    const std::size_t n = scopes.size();
    if ((key == "P" || key == "Property") && strings.size() >= 2 && n >= 2 &&
        (scopes[n - 1] == "Properties70" || scopes[n - 1] == "Properties60") &&
        scopes[n - 2] == "Model" && aborts_assimp_on_a_model(strings[1])) {
      throw Error({path_, line}, "model property '" + strings[0] + "' is of type " + strings[1] +
                                     ", which assimp 5.2 cannot read on a model");
    }
    if (key == "Model" && n >= 1 && scopes[n - 1] == "Objects" && !words.empty())
      models_[words[0]] = strings.empty() ? "" : bare_name(strings[0]);
    if (key == "Deformer" && n >= 1 && scopes[n - 1] == "Objects" && !words.empty() &&
        strings.size() >= 2 && strings[1] == "Cluster") {
      clusters_.insert(words[0]);
    }
    if (key == "C" && n >= 1 && scopes[n - 1] == "Connections" && !strings.empty() &&
        strings[0] == "OO" && words.size() >= 2) {
      connections_.emplace_back(words[0], words[1], line);
    }
  }

  void finish() const {
    std::map<std::string, std::vector<std::pair<std::string, int>>> parents;
    for (const auto& [child, parent, line] : connections_) {
      if (models_.count(child) && models_.count(parent)) parents[child].emplace_back(parent, line);
    }
    check_connection_depth(path_, parents);
    check_skin_bones();
  }

 private:
  // An object's name without its class: "Model::Base" in ASCII, "Base\0\1Model" in binary.
  static std::string bare_name(const std::string& name) {
    if (name.rfind("Model::", 0) == 0) return name.substr(7);
    const std::size_t mark = name.find(std::string("\0\1", 2));
    return mark == std::string::npos ? name : name.substr(0, mark);
  }

  // Two clusters of one skin that move bones of the same name: assimp 5.2 makes them one bone,
  // listed twice in the mesh, and frees it twice (found by fuzz/fbx_meshes.cpp). A cluster's
  // bone is the first model connected to it, a cluster's skin the object it is connected to.
  void check_skin_bones() const {
    std::map<std::string, std::string> skin_of;
    std::map<std::string, std::pair<std::string, int>> bone_of;  // and the connection's line
    for (const auto& [child, parent, line] : connections_) {
      if (clusters_.count(child)) skin_of.emplace(child, parent);
      if (clusters_.count(parent) && models_.count(child))
        bone_of.emplace(parent, std::make_pair(child, line));
    }
    std::map<std::pair<std::string, std::string>, std::string> cluster_of;  // skin, bone name
    for (const auto& [cluster, bone] : bone_of) {
      const auto skin = skin_of.find(cluster);
      if (skin == skin_of.end()) continue;
      const std::string& name = models_.at(bone.first);
      const auto [other, added] = cluster_of.emplace(std::make_pair(skin->second, name), cluster);
      if (!added) {
        throw Error({path_, bone.second},
                    "clusters " + other->second + " and " + cluster + " of skin " + skin->second +
                        " both move a bone named '" + name +
                        "', which assimp 5.2 cannot read (it frees that bone twice)");
      }
    }
  }

  std::string path_;
  std::map<std::string, std::string> models_;  // id: name
  std::set<std::string> clusters_;             // ids
  std::vector<std::tuple<std::string, std::string, int>> connections_;
};

// An ASCII FBX, word by word: its braces' depth (assimp's parser recurses), numbers that are
// not finite (nan, inf: that parser reads them as 0), and its elements.
void check_ascii_fbx(const std::string& path, const std::string& text) {
  ElementChecks checks(path);
  int line = 1, depth = 0;
  bool quoted = false, comment = false;
  std::string word, quote;
  // The keys of the open scopes, and the element being read: its key, the line it starts on,
  // its quoted values and its other words.
  std::vector<std::string> scopes;
  // Per open scope, the value count an array's header declares ("KeyTime: *2 {"), or −1.
  std::vector<long long> counts;
  long long declared = -1;
  bool star = false;  // a '*' read: the next word is a count
  std::string key;
  int key_line = 0;
  std::vector<std::string> strings, words;
  auto check_element = [&] {
    // assimp 5.2 takes the declared count on trust ("KeyTime: *2000000000" with two values).
    if (key == "a" && !counts.empty() && counts.back() >= 0 &&
        static_cast<long long>(words.size()) != counts.back()) {
      throw Error({path, key_line}, "an array of " + std::to_string(words.size()) +
                                        " values where its header declares " +
                                        std::to_string(counts.back()) + " (*" +
                                        std::to_string(counts.back()) + ")");
    }
    checks.check(scopes, key, strings, words, key_line);
    key.clear();
    strings.clear();
    words.clear();
  };
  auto check_word = [&] {
    std::string lower;
    for (char c : word) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!word.empty()) words.push_back(word);
    if (star && !word.empty()) {
      char* end = nullptr;
      const long long count = std::strtoll(word.c_str(), &end, 10);
      declared = *end == '\0' && count >= 0 ? count : -1;
      star = false;
    }
    word.clear();
    if (!lower.empty() && (lower[0] == '-' || lower[0] == '+')) lower.erase(0, 1);
    if (lower == "nan" || lower == "inf" || lower == "infinity" ||
        lower.find("#inf") != std::string::npos || lower.find("#qnan") != std::string::npos ||
        lower.find("#ind") != std::string::npos) {
      throw Error({path, line}, "'" + lower + "' is not a finite number");
    }
  };
  for (const char c : text) {
    if (c == '\n') {
      check_word();
      ++line;
      comment = quoted = false;
      continue;
    }
    if (comment) continue;
    if (quoted && c != '"') {
      quote += c;
      continue;
    }
    if (c == '"') {
      if (quoted) strings.push_back(quote);
      quote.clear();
      quoted = !quoted;
    } else if (c == ';' || std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == ':' ||
               c == '{' || c == '}' || c == '*') {
      if (c == ':' && !word.empty()) {  // a key: the element before it ends
        const std::string next = word;
        check_element();
        key = next;
        key_line = line;
        word.clear();
      }
      check_word();
      comment = c == ';';
      if (c == '*') star = true;
      if (c == '{' || c == '}') {
        const std::string scope = key;
        check_element();
        if (c == '{') {
          if (++depth > kMaxNesting) fail_nesting(path, line);  // assimp's parser recurses
          scopes.push_back(scope);
          counts.push_back(declared);
        } else {
          --depth;
          if (!scopes.empty()) scopes.pop_back();
          if (!counts.empty()) counts.pop_back();
        }
        declared = -1;
        star = false;
      }
    } else {
      word += c;
    }
  }
  check_word();
  check_element();
  checks.finish();
}

// The unsigned little-endian number of `width` bytes at `at` (in range: the caller checks).
std::uint64_t little_endian(const std::string& bytes, std::size_t at, int width) {
  std::uint64_t value = 0;
  for (int k = width - 1; k >= 0; --k)
    value = value << 8 | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(k)]);
  return value;
}

// The values of a binary record's properties, bytes [at, stop): its strings ('S'), and its
// integers in decimal ('Y', 'I', 'L': ids and connections are 'L'); raw data, floating-point
// numbers and arrays are stepped over. Stops at the first property that does not fit.
void read_binary_properties(const std::string& bytes, std::size_t at, std::size_t stop,
                            std::uint64_t count, std::vector<std::string>& strings,
                            std::vector<std::string>& words) {
  auto fits = [&](std::uint64_t n) { return n <= stop - at; };
  for (std::uint64_t k = 0; k < count && fits(1); ++k) {
    const char type = bytes[at++];
    std::uint64_t size = 0;
    switch (type) {
      case 'C':
        size = 1;
        break;
      case 'Y':
        size = 2;
        break;
      case 'I':
      case 'F':
        size = 4;
        break;
      case 'L':
      case 'D':
        size = 8;
        break;
      case 'S':
      case 'R':
        if (!fits(4)) return;
        size = little_endian(bytes, at, 4);
        at += 4;
        break;
      case 'f':
      case 'd':
      case 'l':
      case 'i':
      case 'b':  // length, encoding, bytes, then data
        if (!fits(12)) return;
        size = little_endian(bytes, at + 8, 4);
        at += 12;
        break;
      default:
        return;
    }
    if (!fits(size)) return;
    if (type == 'S') strings.push_back(bytes.substr(at, size));
    if (type == 'Y')
      words.push_back(std::to_string(static_cast<std::int16_t>(little_endian(bytes, at, 2))));
    if (type == 'I')
      words.push_back(std::to_string(static_cast<std::int32_t>(little_endian(bytes, at, 4))));
    if (type == 'L')
      words.push_back(std::to_string(static_cast<std::int64_t>(little_endian(bytes, at, 8))));
    at += size;
  }
}

// A binary FBX, record by record (each gives the file offset where it ends, its nested records
// before that): their depth (assimp's tokenizer reads nested records by recursion) and the
// elements. Offsets are 4 bytes before version 7500, 8 from it; a record of zeros ends a list.
void check_binary_fbx(const std::string& path, const std::string& bytes) {
  constexpr std::size_t kHeader = 27;  // "Kaydara FBX Binary  \0", 0x1a 0x00, the version
  if (bytes.size() < kHeader) return;
  const int width = little_endian(bytes, 23, 4) >= 7500 ? 8 : 4;
  const std::size_t record_header = 3 * static_cast<std::size_t>(width) + 1;
  ElementChecks checks(path);
  std::vector<std::string> scopes;  // the open records' names
  std::vector<std::uint64_t> ends;  // and where they end
  std::size_t at = kHeader;
  while (record_header <= bytes.size() - at) {
    while (!ends.empty() && at >= ends.back()) {
      ends.pop_back();
      scopes.pop_back();
    }
    const std::uint64_t end = little_endian(bytes, at, width);
    const std::uint64_t count = little_endian(bytes, at + width, width);
    const std::uint64_t length = little_endian(bytes, at + 2 * width, width);
    const std::size_t name_length = static_cast<unsigned char>(bytes[at + 3 * width]);
    if (end == 0) {  // a null record: the end of the open record's list, or of the file's
      if (ends.empty()) break;
      at += record_header;
      continue;
    }
    const std::size_t properties = at + record_header + name_length;
    if (end <= at || end > bytes.size() || properties > end || length > end - properties)
      break;  // malformed: assimp's own error
    const std::string name = bytes.substr(at + record_header, name_length);
    std::vector<std::string> strings, words;
    read_binary_properties(bytes, properties, properties + length, count, strings, words);
    checks.check(scopes, name, strings, words, 0);
    const std::size_t children = properties + length;
    if (children < end) {
      scopes.push_back(name);
      ends.push_back(end);
      if (static_cast<int>(ends.size()) > kMaxNesting) fail_nesting(path, 0);
      at = children;
    } else {
      at = end;
    }
  }
  checks.finish();
}

}  // namespace

void check_fbx_for_assimp(const std::string& path) {
  const std::string bytes = read_text_file(path);
  if (bytes.rfind("Kaydara FBX Binary", 0) == 0) {
    check_binary_fbx(path, bytes);
  } else {
    check_ascii_fbx(path, bytes);
  }
}

}  // namespace sinew
