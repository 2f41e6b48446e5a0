#pragma once
// The scene's JSON form: {"format": "orientlab-scene", "version": 1, ...} (docs/scene-format.md).
// Strict: an unknown key, a wrong type, a wrong format/version, an out-of-range number or an invalid rotation is a
// ParseError naming the source and the key path (`scene.json: /orientation/value: expected 3 numbers for
// euler-ZYX, got 4`); a JSON syntax error names line and column. Missing keys take the defaults of scene.hpp.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "scene/scene.hpp"

namespace scene {

struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kFormatName = "orientlab-scene";
inline constexpr int kFormatVersion = 1;

// `source` names the text in messages (a file name, "stdin", "SHOT.png:orientlab:scene").
Scene parse_scene(std::string_view text, const std::string& source);

// Reads and parses a file (a regular file of at most kMaxSceneBytes); a relative OBJ mesh path is taken relative to the file's directory and stored
// absolute, and a missing mesh file is an error at /mesh.
Scene load_scene_file(const std::filesystem::path& path);

// A scene embedded in a PNG (`render --from-png`, golden files): untrusted, since PNGs are shared. Its mesh
// may be only the built-in airplane or a regular file in the PNG's own folder or below (a relative path with
// no "..", whose real path — symbolic links followed — stays below that folder); it is stored absolute.
Scene parse_embedded_scene(std::string_view text, const std::filesystem::path& png);

// Why the scene's image is too large to render (scene/limits.hpp: width × height, × msaa), or "".
std::string size_problem(const Scene& s);

// Canonical JSON with every key written (defaults included), so it documents itself inside a PNG.
// parse_scene(write_scene(s)) == s for every valid s.
std::string write_scene(const Scene& s);

}  // namespace scene
