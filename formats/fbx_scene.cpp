#include "formats/fbx_scene.h"

#if SINEW_HAVE_ASSIMP

#include <cctype>
#include <cmath>

#include <assimp/config.h>

#include "formats/nesting_depth.h"
#include "formats/numbers.h"
#include "formats/text_file.h"
#include "lib/core/error.h"
#include "lib/core/input_file.h"

namespace sinew {
namespace {

// An ASCII FBX nested deeper than assimp's recursive parser can take, or with numbers that
// are not finite (nan, inf), which that parser reads as 0: found here first, at their line. A
// binary FBX's numbers reach the reader as they are.
void check_ascii_fbx(const std::string& path) {
  const std::string text = read_text_file(path);
  if (text.rfind("Kaydara FBX Binary", 0) == 0) return;
  int line = 1, depth = 0;
  bool quoted = false, comment = false;
  std::string word;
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
    if (comment || (quoted && c != '"')) continue;
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ';' || std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == ':' ||
               c == '{' || c == '}' || c == '*') {
      check_word();
      comment = c == ';';
      if (c == '{' && ++depth > kMaxNesting) fail_nesting(path, line);  // assimp's parser recurses
      if (c == '}') --depth;
    } else {
      word += c;
    }
  }
  check_word();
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
