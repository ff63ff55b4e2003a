#pragma once
// What sinew's glTF 2.0 readers share (hull-gen's meshes, formats/gltf.h; mocap-to-vectors'
// animations, formats/gltf_animation.h): loading a .gltf or .glb through tinygltf, the node
// hierarchy, node properties, and accessors read with every index and byte range checked.
// Every failure is a sinew::Error naming the file.

#include <string>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>  // Debian ships tinygltf compiled: no TINYGLTF_IMPLEMENTATION here

namespace sinew {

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
  // floats, or normalized integers (mapped as the specification says) where
  // `normalized_integers` allows them. Strided views and sparse accessors are read; an
  // accessor without a buffer view starts from zeros. `what` names the accessor's use in
  // messages. Every value is finite, or it is an Error.
  std::vector<double> accessor_values(int index, int type, bool normalized_integers,
                                      const std::string& what) const;

 private:
  const tinygltf::BufferView& buffer_view(int index, const std::string& what) const;
  // The bytes of buffer view `index` from `offset` on, at least `needed` of them.
  const unsigned char* view_bytes(int index, std::size_t offset, std::size_t needed,
                                  const std::string& what) const;
  void substitute_sparse(const tinygltf::Accessor& accessor, std::size_t element_size,
                         const std::string& what, std::vector<double>& values) const;

  std::string file_name_;
  tinygltf::Model model_;
};

}  // namespace sinew
