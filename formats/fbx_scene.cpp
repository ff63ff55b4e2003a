#include "formats/fbx_scene.h"

#if SINEW_HAVE_ASSIMP

#include <cmath>
#include <string>

#include <assimp/config.h>

#include "formats/fbx_precheck.h"
#include "formats/numbers.h"
#include "lib/core/error.h"
#include "lib/core/input_file.h"

namespace sinew {

FbxScene::FbxScene(const std::string& path) : path_(path) {
  importer_.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS,
                            false);  // fold pivots into the nodes
  importer_.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, true);
  check_input_file(path);
  check_fbx_for_assimp(path);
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
