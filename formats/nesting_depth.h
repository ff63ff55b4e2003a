#pragma once
// How deep a text's brackets nest, checked before a library that parses it by recursion
// (tinygltf's JSON, assimp's ASCII FBX) sees it: 20,000 nested '[' overflow their stack, a crash
// with no message. Real files nest a dozen levels; kMaxNesting is far past any of them.

#include <string>
#include <string_view>

namespace sinew {

constexpr int kMaxNesting = 256;

struct NestingSyntax {
  std::string_view open, close;  // the bracket characters
  char comment = 0;              // starts a comment to the end of the line (0: none)
  bool escapes = false;          // a backslash escapes the next character in a string
};
inline constexpr NestingSyntax kJsonNesting{"[{", "]}", 0, true};
inline constexpr NestingSyntax kFbxNesting{"{", "}", ';', false};

// An Error at the line of `text` (of `file_name`) where its brackets, outside "strings" and
// comments, nest deeper than kMaxNesting.
void check_nesting_depth(const std::string& file_name, std::string_view text,
                         const NestingSyntax& syntax);

}  // namespace sinew
