#pragma once
// What the demo remembers between runs: the UI scale chosen with Ctrl +/− for the projector in
// this room. Stored as JSON in $XDG_CONFIG_HOME/orientlab/settings.json (~/.config/... by default).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace app {

struct Settings {
  float ui_scale = 0.0f;  // 0: not chosen yet (the app picks one from the window size and DPI)
  std::string screenshots_dir;  // last folder chosen in the panel (empty: the default)
  bool operator==(const Settings&) const = default;
};

std::filesystem::path settings_path();  // empty if neither XDG_CONFIG_HOME nor HOME is set

// A missing file gives defaults. Anything else wrong gives defaults for what it touches and one line in
// *warnings naming the file (and the key): a file that is not a regular file (a FIFO is refused without
// blocking), over 64 KiB, nested deeper than 8 levels, not JSON, not an object; a value of the wrong type or
// out of range, a key that is no setting. The demo must start anyway, in front of 200 students.
Settings load_settings(const std::filesystem::path& path, std::vector<std::string>* warnings);
// Atomic (temporary file, then rename). Returns false with a message on failure.
bool save_settings(const std::filesystem::path& path, const Settings& s, std::string* error);

}  // namespace app
