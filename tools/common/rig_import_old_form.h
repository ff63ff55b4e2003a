#pragma once
// rig-import's command line before its subcommands, read for one release: the way in was
// guessed from the options (--hulls, --joints and --muscles: the thesis's; else --mjcf IN.xml
// named the model), and --mjcf was the thesis way's MuJoCo export.

#include <string>
#include <vector>

// The words of the command line, an old-form one rewritten as a subcommand's (with a warning
// on standard error): --hulls/--joints/--muscles → "thesis" with --mjcf as --mjcf-out, else
// "mjcf" with --mjcf's value as the model.
std::vector<std::string> rig_import_words(int argc, char** argv);
