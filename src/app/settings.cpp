#include "app/settings.hpp"

#include <cstdlib>
#include <fstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "sys/files.hpp"

namespace app {

std::filesystem::path settings_path() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    return std::filesystem::path(xdg) / "orientlab" / "settings.json";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".config" / "orientlab" / "settings.json";
  return {};
}

Settings load_settings(const std::filesystem::path& path, std::string* warning) {
  Settings s;
  if (path.empty()) return s;
  std::ifstream in(path);
  if (!in) return s;  // never saved yet
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.contains("ui_scale")) {
      const float v = j.at("ui_scale").get<float>();
      if (v >= 0.5f && v <= 4.0f) s.ui_scale = v;
    }
    if (j.contains("screenshots_dir")) s.screenshots_dir = j.at("screenshots_dir").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    if (warning) *warning = path.string() + ": ignored (" + e.what() + ")";
    return Settings{};
  }
  return s;
}

bool save_settings(const std::filesystem::path& path, const Settings& s, std::string* error) {
  if (path.empty()) return true;
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  nlohmann::json j;
  j["ui_scale"] = s.ui_scale;
  if (!s.screenshots_dir.empty()) j["screenshots_dir"] = s.screenshots_dir;
  try {
    sys::write_file_atomically(path, j.dump(2) + "\n", sys::Replace::yes);
  } catch (const sys::FileError& e) {
    if (error) *error = e.what();
    return false;
  }
  return true;
}

}  // namespace app
