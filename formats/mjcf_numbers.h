#pragma once
// A MuJoCo model's numbers checked before MuJoCo reads them: MuJoCo 2.2 reads "nan" in an
// attribute as 0 (a body's pos="nan 0 0" places it at the origin; its mass="nan" is ignored)
// and compiles on. rig-import mjcf refuses such a file instead, naming where.

#include <string>

namespace sinew {

// Every attribute of the MJCF file at `path`, and of the files it includes (<include file=...>,
// relative to the model's folder, as MuJoCo resolves them), whose value is a list of numbers with
// one of them "nan" or "inf" (in any case, with a sign): an Error at its file and line naming
// the element (and its name=) and the attribute; so is a negative mass= or density=. Names,
// classes and paths are not numbers and are left alone. A file that cannot be read is left to
// MuJoCo to refuse.
void check_mjcf_numbers(const std::string& path);

}  // namespace sinew
