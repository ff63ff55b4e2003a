#include "formats/fbx_scene.h"

#if SINEW_HAVE_ASSIMP

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include <assimp/config.h>

#include "formats/nesting_depth.h"
#include "formats/numbers.h"
#include "formats/text_file.h"
#include "lib/core/error.h"
#include "lib/core/input_file.h"

namespace sinew {
namespace {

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
  std::vector<std::string> strings;
  auto check_element = [&] {
    const std::size_t n = scopes.size();
    if ((key == "P" || key == "Property") && strings.size() >= 2 && n >= 2 &&
        (scopes[n - 1] == "Properties70" || scopes[n - 1] == "Properties60") &&
        scopes[n - 2] == "Model" && aborts_assimp_on_a_model(strings[1])) {
      throw Error({path, key_line}, "model property '" + strings[0] + "' is of type " + strings[1] +
                                        ", which assimp 5.2 cannot read on a model");
    }
    key.clear();
    strings.clear();
  };
  auto check_word = [&] {
    std::string lower;
    for (char c : word) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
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
