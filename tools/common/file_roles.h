#pragma once
// The files a run reads and writes, as its options name them, checked before any work starts:
// an output that names an input would replace it, and two outputs naming one file would
// overwrite each other, so either is a usage error. Files are compared by identity (formats/
// text_file.h same_file), not by spelling: "./a.vec", a link to it and "a.vec" are one file.

#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace sinew {

class FileRoles {
 public:
  // Registers an option (or positional) whose values are files the run reads, or writes.
  CLI::Option* input(CLI::Option* option);
  CLI::Option* output(CLI::Option* option);
  // `output` may name the file `input` names: a checkpoint the run reads and then updates in
  // place (train-controller --resume and --population-file).
  void updates(CLI::Option* input, CLI::Option* output);

  // Throws UsageError (usage_error.h) for an output naming an input or another output.
  void check() const;

 private:
  std::vector<CLI::Option*> inputs_, outputs_;
  std::vector<std::pair<CLI::Option*, CLI::Option*>> updates_;
};

}  // namespace sinew
