#include "formats/fbx_scene.h"

#if SINEW_HAVE_ASSIMP

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <assimp/config.h>

#include "formats/nesting_depth.h"
#include "formats/numbers.h"
#include "formats/text_file.h"
#include "lib/core/error.h"
#include "lib/core/input_file.h"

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

// An ASCII FBX nested deeper than assimp's recursive parser can take, with numbers that are not
// finite (nan, inf), which that parser reads as 0, or with a Model property of a type that
// makes assimp abort: found here first, at their line. A binary FBX's numbers reach the reader as
// they are (and its model properties are not checked).
void check_ascii_fbx(const std::string& path) {
  const std::string text = read_text_file(path);
  if (text.rfind("Kaydara FBX Binary", 0) == 0) return;
  int line = 1, depth = 0;
  bool quoted = false, comment = false;
  std::string word, quote;
  // The keys of the open scopes ("Objects", "Model", "Properties70"), and the element being
  // read: its key ("P"), the line it starts on and its quoted values.
  std::vector<std::string> scopes;
  std::string key;
  int key_line = 0;
  std::vector<std::string> strings, words;
  // The models (their ids), and their parents by the connections ("C: "OO", child, parent",
  // with the line): assimp's converter walks the models' tree recursively, so a cycle in it (a
  // model its own ancestor) or a chain of more than kMaxNesting models overflows its stack.
  std::set<std::string> models;
  std::vector<std::tuple<std::string, std::string, int>> connections;
  auto check_element = [&] {
    const std::size_t n = scopes.size();
    if ((key == "P" || key == "Property") && strings.size() >= 2 && n >= 2 &&
        (scopes[n - 1] == "Properties70" || scopes[n - 1] == "Properties60") &&
        scopes[n - 2] == "Model" && aborts_assimp_on_a_model(strings[1])) {
      throw Error({path, key_line}, "model property '" + strings[0] + "' is of type " + strings[1] +
                                        ", which assimp 5.2 cannot read on a model");
    }
    if (key == "Model" && n >= 1 && scopes[n - 1] == "Objects" && !words.empty())
      models.insert(words[0]);
    if (key == "C" && n >= 1 && scopes[n - 1] == "Connections" && !strings.empty() &&
        strings[0] == "OO" && words.size() >= 2) {
      connections.emplace_back(words[0], words[1], key_line);
    }
    key.clear();
    strings.clear();
    words.clear();
  };
  auto check_word = [&] {
    std::string lower;
    for (char c : word) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!word.empty()) words.push_back(word);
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
      if (c == '{' || c == '}') {
        const std::string scope = key;
        check_element();
        if (c == '{') {
          if (++depth > kMaxNesting) fail_nesting(path, line);  // assimp's parser recurses
          scopes.push_back(scope);
        } else {
          --depth;
          if (!scopes.empty()) scopes.pop_back();
        }
      }
    } else {
      word += c;
    }
  }
  check_word();
  check_element();
  std::map<std::string, std::vector<std::pair<std::string, int>>> parents;
  for (const auto& [child, parent, at] : connections) {
    if (models.count(child) && models.count(parent)) parents[child].emplace_back(parent, at);
  }
  check_connection_depth(path, parents);
}

}  // namespace

FbxScene::FbxScene(const std::string& path) : path_(path) {
  importer_.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS,
                            false);  // fold pivots into the nodes
  importer_.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, true);
  check_input_file(path);
  check_ascii_fbx(path);
  scene_ = importer_.ReadFile(path, 0);
  if (!scene_ || !scene_->mRootNode) {
    std::string error = importer_.GetErrorString();
    throw Error({path, 0}, "not a readable FBX file: " +
                               (error.empty() ? std::string("unknown error") : error));
  }
}

std::optional<double> FbxScene::units_per_metre() const {
  if (!scene_->mMetaData) return std::nullopt;
  float as_float = 0;
  double factor = 0;
  if (scene_->mMetaData->Get("UnitScaleFactor", as_float)) {
    factor = as_float;
  } else if (!scene_->mMetaData->Get("UnitScaleFactor", factor)) {
    return std::nullopt;
  }
  if (!(factor > 0) || !std::isfinite(factor))
    throw Error({path_, 0}, "UnitScaleFactor " + format_double(factor) + " is not a length unit");
  return 100 / factor;
}

}  // namespace sinew

#endif
