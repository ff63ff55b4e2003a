#include "formats/fbx_scene.h"

#if SINEW_HAVE_ASSIMP

#include <cmath>
#include <cstring>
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

Eigen::Affine3d to_affine(const aiMatrix4x4& m) {
  Eigen::Affine3d X;
  X.matrix() << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2,
      m.d3, m.d4;
  return X;
}

std::vector<int> bone_of_vertices(const aiMesh& mesh) {
  std::vector<float> best(mesh.mNumVertices, 0);
  std::vector<int> bone_of(mesh.mNumVertices, -1);
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    const aiBone& bone = *mesh.mBones[b];
    for (unsigned w = 0; w < bone.mNumWeights; ++w) {
      const aiVertexWeight& weight = bone.mWeights[w];
      if (weight.mVertexId >= mesh.mNumVertices || !(weight.mWeight > 0)) continue;
      float& most = best[weight.mVertexId];
      int& bone_of_vertex = bone_of[weight.mVertexId];
      if (weight.mWeight > most ||
          (weight.mWeight == most &&
           std::strcmp(bone.mName.C_Str(), mesh.mBones[bone_of_vertex]->mName.C_Str()) < 0)) {
        most = weight.mWeight;
        bone_of_vertex = static_cast<int>(b);
      }
    }
  }
  return bone_of;
}

}  // namespace sinew

#endif
