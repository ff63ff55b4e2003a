#pragma once
// What sinew's fuzz targets share (fuzz/README.md). Each target is one libFuzzer entry,
// LLVMFuzzerTestOneInput, over one reader: the bytes in, the reader called as a tool calls it.
// A refusal the user would read as `tool: file:line: message` (sinew::Error, and UsageError
// and CLI11's ParseError for the command line) is a clean answer to a malformed input and is
// caught here; anything else escapes the target and is a finding: a crash, a sanitizer's report,
// another exception ("internal error" in a tool), or a run past the fuzzer's time limit.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "lib/core/error.h"

namespace sinew::fuzz {

// The fuzzer's bytes as text (a reader's `contents`): every byte, zeros included.
inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Calls `read`; a sinew::Error from it is a clean refusal.
template <class Read>
void refuses_cleanly(Read&& read) {
  try {
    read();
  } catch (const Error&) {
  }
}

// The bytes as a file of this process's own, for the readers that take a path: NAME in a
// folder made once per process (under $TMPDIR, else /tmp), rewritten by each input and
// removed when the object goes.
class InputFile {
 public:
  InputFile(const std::uint8_t* data, std::size_t size, const std::string& name);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::string& path() const { return path_; }
  // The folder the file is in (a glTF's external buffers are looked up there).
  const std::string& folder() const { return folder_; }

 private:
  std::string folder_, path_;
};

// The name a glTF input is read under: "scene.glb" where its bytes start as a GLB's do ("glTF"),
// else "scene.gltf" (the readers tell them apart by the extension, as the tools do).
inline std::string gltf_file_name(const std::uint8_t* data, std::size_t size) {
  return size >= 4 && std::string_view(reinterpret_cast<const char*>(data), 4) == "glTF"
             ? "scene.glb"
             : "scene.gltf";
}

// The repository's root (where the targets find the fixtures they read once, such as the rig
// a muscle table names).
std::string source_root();

}  // namespace sinew::fuzz
