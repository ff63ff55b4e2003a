#pragma once
// How deep a text's brackets nest, checked before a library that parses it by recursion
// (tinygltf's JSON, assimp's ASCII FBX) sees it: 20,000 nested '[' overflow their stack, a crash
// with no message. Real files nest a dozen levels; kMaxNesting is far past any of them.

#include <string>
#include <string_view>

namespace sinew {

constexpr int kMaxNesting = 256;

// The Error at `file_name`:`line`, where brackets went deeper than kMaxNesting.
[[noreturn]] void fail_nesting(const std::string& file_name, int line);

// An Error (fail_nesting) where the arrays and objects of the JSON `text` nest deeper than
// kMaxNesting (brackets inside strings do not count). An ASCII FBX's braces are counted by the
// FBX reader's own scan of its words (fbx_animation.cpp).
void check_json_nesting(const std::string& file_name, std::string_view text);

}  // namespace sinew
