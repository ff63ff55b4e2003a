#pragma once
// What an FBX file must not hold before assimp 5.2 reads it, where assimp would crash rather than
// refuse it: records nested deeper than its recursive parsers take (kMaxNesting), a cycle or a
// chain deeper than kMaxNesting in the models' connections (its converter walks them by
// recursion), a Model property of a type its metadata cannot hold (it aborts), two clusters of
// one skin moving bones of one name (it frees the bone twice), and, in an ASCII
// FBX, numbers that are not finite (its parser reads nan as 0) and an array whose values are
// not as many as its header declares ("KeyTime: *2000000000" with two: assimp trusts the count).
// Both encodings are scanned without recursion: ASCII by its words, binary by its records (a binary
// file's numbers reach the readers as they are, and are checked there).

#include <string>

namespace sinew {

// A sinew::Error naming `path` (and, in an ASCII file, the line) on the first such finding; a
// file too malformed to scan is left to assimp's own error.
void check_fbx_for_assimp(const std::string& path);

}  // namespace sinew
