// Where quakerail finds its own files at run time (figure scripts, bundled cases and data):
// nothing is baked in but a path relative to the program, so a moved or installed program
// finds them.
#pragma once

#include <string>

namespace quakerail {

/// Folder of the running program (from /proc/self/exe); empty if it cannot be read.
std::string program_dir();

/// quakerail's shared folder, holding scripts/ (figure scripts) and cases/ (bundled cases,
/// cases/data: vehicles, profiles, records). The first of these that holds scripts/:
///  1. $QUAKERAIL_SHARE_DIR, if set;
///  2. <program dir>/share/quakerail (the build tree: CMake links it to the source tree);
///  3. <program dir>/QUAKERAIL_SHARE_RELATIVE (the installed layout, "../share/quakerail").
/// If none does, the installed-layout path (3), so that messages name where it was looked for.
std::string share_dir();

}  // namespace quakerail
