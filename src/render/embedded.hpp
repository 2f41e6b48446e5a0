// Files embedded into the binary at build time (cmake/embed.cmake): the GLSL shaders and the
// built-in assets, so orientlab needs nothing from the source tree at run time.
#pragma once

#include <span>
#include <string_view>

namespace render {

struct EmbeddedFile {
  std::string_view name;  // path relative to shaders/ or assets/, e.g. "mesh.vert.glsl"
  std::string_view text;
};

namespace embedded {
std::span<const EmbeddedFile> shader_files();  // shaders/*.glsl
std::span<const EmbeddedFile> asset_files();   // assets/*.obj, *.mtl
}  // namespace embedded

// The embedded file called `name` in `files`; throws std::runtime_error naming it if absent.
std::string_view find_embedded(std::span<const EmbeddedFile> files, std::string_view name);

}  // namespace render
