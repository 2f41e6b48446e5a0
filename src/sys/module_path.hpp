// Where orientlab's loadable modules (the OpenImageIO plugin orientlab-image.so, and any other) are looked for:
// relative to the running executable, so both the build tree and an installed (and moved) folder work.
//   <exe dir>/NAME                    the build tree: build/orientlab beside build/orientlab-image.so
//   <exe dir>/../lib/orientlab/NAME   an installation: P/bin/orientlab and P/lib/orientlab/NAME
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

namespace sys {

// The folder of the running executable (/proc/self/exe resolved), or empty if it cannot be read.
std::filesystem::path executable_dir();

// The places to try for the module file `file_name` (e.g. "orientlab-image.so"), in order; empty if the
// executable's folder is unknown. Knows no module by name: every module's loader calls it.
std::vector<std::filesystem::path> module_candidates(std::string_view file_name);

}  // namespace sys
