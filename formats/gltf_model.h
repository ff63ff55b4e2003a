#pragma once
// What sinew's glTF 2.0 readers share (hull-gen's meshes, formats/gltf.h; mocap-to-vectors'
// animations, formats/gltf_animation.h): loading a .gltf or .glb through tinygltf, the node
// hierarchy, node properties, and accessors read with every index and byte range checked.
// Every failure is a sinew::Error naming the file.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>  // Debian ships tinygltf compiled: no TINYGLTF_IMPLEMENTATION here
#include <Eigen/Core>

namespace sinew {

// What an accessor's components may be (glTF 2.0, "Accessor data types").
enum class Components {
  Floats,              // floats only (POSITION, key times)
  FloatsOrNormalized,  // floats, or normalized integers mapped to [0, 1] or [−1, 1]
  Indices,             // unsigned bytes or shorts, as they are (JOINTS_0)
};

class GltfModel {
 public:
  // Parses a .gltf (JSON, `binary` false) or .glb held in `bytes`; external buffers are looked
  // up in `base_dir`. Images are not decoded.
  GltfModel(std::string file_name, std::string_view bytes, bool binary,
            const std::string& base_dir);
  // The file at `path`, binary when its extension is .glb (in any case).
  static GltfModel read_file(const std::string& path);

  const tinygltf::Model& model() const { return model_; }
  const std::string& file_name() const { return file_name_; }
  [[noreturn]] void fail(const std::string& message) const;

  // Each node's parent, −1 for a root. A child that does not exist, a node with two parents
  // or that is its own parent is an Error.
  std::vector<int> node_parents() const;

  // Whether a node property (`translation`, `rotation`, `scale`, `matrix`) is given: false
  // when empty; an Error naming `what` and `name` when it has other than `size` numbers or
  // one is not finite.
  bool node_property(const std::vector<double>& values, std::size_t size, const char* name,
                     const std::string& what) const;

  // The numbers of accessor `index`, element after element, as doubles. `type` is the
  // accessor type it must have (TINYGLTF_TYPE_SCALAR, _VEC3, ...); its components must be
  // of the `kind` given (normalized integers mapped as the specification says). Strided views and
  // sparse accessors are read; an accessor without a buffer view starts from zeros. `what` names
  // the accessor's use in messages. Every value is finite, or it is an Error.
  std::vector<double> accessor_values(int index, int type, Components kind,
                                      const std::string& what) const;

  // A primitive's POSITION data (none where it has none).
  std::vector<Eigen::Vector3d> positions(const tinygltf::Primitive& primitive,
                                         const std::string& what) const;

  // Skin `skin`'s inverse bind matrices, one per joint in its order (identity where the skin
  // gives none). A skin that does not exist, a joint that is not a node or a count that is not
  // the joints' is an Error.
  std::vector<Eigen::Matrix4d> inverse_bind_matrices(int skin, const std::string& what) const;

  // The positions of skinned node `node`'s mesh (as given: the bind pose) by the node of the
  // joint each weighs most (JOINTS_0 and WEIGHTS_0; of equal weights the first; a vertex of
  // no weight is left out). A primitive without the two attributes, or other counts than its
  // POSITION's, is an Error.
  std::map<int, std::vector<Eigen::Vector3d>> points_by_joint(const tinygltf::Node& node,
                                                              const std::string& what) const;

 private:
  // For each vertex of `primitive` (of a node skinned by `skin`), the node of the joint with
  // the largest weight, −1 where every weight is 0.
  std::vector<int> dominant_joints(const tinygltf::Primitive& primitive, int skin,
                                   const std::string& what) const;
  const tinygltf::BufferView& buffer_view(int index, const std::string& what) const;
  // The bytes of buffer view `index` from `offset` on, at least `needed` of them.
  const unsigned char* view_bytes(int index, std::size_t offset, std::size_t needed,
                                  const std::string& what) const;
  void substitute_sparse(const tinygltf::Accessor& accessor, std::size_t element_size, bool indices,
                         const std::string& what, std::vector<double>& values) const;

  std::string file_name_;
  tinygltf::Model model_;
};

}  // namespace sinew
