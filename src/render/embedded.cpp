// Looking up an embedded file (no GL: the OBJ loader uses it for the built-in airplane too).
#include "render/embedded.hpp"

#include <stdexcept>
#include <string>

namespace render {

std::string_view find_embedded(std::span<const EmbeddedFile> files, std::string_view name) {
  for (const EmbeddedFile& f : files)
    if (f.name == name) return f.text;
  throw std::runtime_error("no embedded file named '" + std::string(name) + "'");
}

}  // namespace render
