#include "app/settings.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include "sys/files.hpp"
#include "sys/text.hpp"

namespace app {
namespace {

namespace fs = std::filesystem;

// The file is the user's own, but anything may stand at that path (a FIFO, a huge or deeply nested file left by
// another program): it is read like a scene file, and what is wrong is skipped with a warning, never a stop.
constexpr std::uintmax_t kMaxSettingsBytes = 64 * 1024;
constexpr int kMaxSettingsDepth = 8;
constexpr std::size_t kMaxFolderBytes = 4096;  // a path the file system could take (PATH_MAX)

// What the reader refuses before nlohmann's parser sees it (a parse error of its own would say less).
struct TooDeep : std::runtime_error {  // nesting past kMaxSettingsDepth
  using std::runtime_error::runtime_error;
};
struct NotText : std::runtime_error {  // a NUL byte: JSON text has none, so the file is something else
  using std::runtime_error::runtime_error;
};

// The nesting is refused as the parser descends, before any deeper structure is built.
nlohmann::json parse_with_depth_limit(const std::string& text) {
  const nlohmann::json::parser_callback_t limit = [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxSettingsDepth)
      throw TooDeep("nested deeper than " + std::to_string(kMaxSettingsDepth) + " levels");
    return true;
  };
  return nlohmann::json::parse(text, limit);
}

// The file's text, or nothing (a missing file: never saved yet, silently; anything else with a warning).
std::optional<std::string> read_settings_text(const fs::path& path, std::vector<std::string>& warnings) {
  try {
    return sys::read_regular_file(path, kMaxSettingsBytes, "the settings file");
  } catch (const sys::FileError& e) {
    std::error_code ec;
    if (fs::symlink_status(path, ec).type() != fs::file_type::not_found)
      warnings.push_back(std::string(e.what()) + " (ignored: the defaults are used)");
    return std::nullopt;
  }
}

void take_ui_scale(const nlohmann::json& v, Settings& s, std::string& why) {
  if (!v.is_number()) {
    why = "not a number";
    return;
  }
  const double scale = v.get<double>();
  if (std::isfinite(scale) && scale >= 0.5 && scale <= 4.0) s.ui_scale = static_cast<float>(scale);
  else why = "outside 0.5 ... 4";
}

void take_screenshots_dir(const nlohmann::json& v, Settings& s, std::string& why) {
  if (!v.is_string()) {
    why = "not a string";
    return;
  }
  const std::string& dir = v.get_ref<const std::string&>();
  if (dir.empty() || dir.size() > kMaxFolderBytes || dir.find('\0') != std::string::npos)
    why = "not a folder's path (empty, over " + std::to_string(kMaxFolderBytes) + " bytes or with a NUL)";
  else s.screenshots_dir = dir;
}

}  // namespace

std::filesystem::path settings_path() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    return std::filesystem::path(xdg) / "orientlab" / "settings.json";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".config" / "orientlab" / "settings.json";
  return {};
}

Settings load_settings(const std::filesystem::path& path, std::vector<std::string>* warnings) {
  std::vector<std::string> said;
  Settings s;
  const std::string name = sys::escaped(path.string());
  const std::optional<std::string> text = path.empty() ? std::nullopt : read_settings_text(path, said);
  nlohmann::json j;
  if (text) {
    try {
      if (text->find('\0') != std::string::npos) throw NotText("a NUL byte (a settings file is JSON text)");
      j = parse_with_depth_limit(*text);
      if (!j.is_object()) said.push_back(name + ": not a JSON object (ignored: the defaults are used)");
    } catch (const std::exception& e) {  // nlohmann's parse and range errors, TooDeep, NotText
      said.push_back(name + ": ignored, the defaults are used (" + sys::escaped(e.what()) + ")");
    }
  }
  if (j.is_object())
    for (const auto& [key, value] : j.items()) {
      std::string why;
      if (key == "ui_scale") take_ui_scale(value, s, why);
      else if (key == "screenshots_dir") take_screenshots_dir(value, s, why);
      else why = "not a setting";
      if (!why.empty()) said.push_back(name + ": " + sys::short_token(key) + ": " + why + " (ignored)");
    }
  if (warnings) *warnings = std::move(said);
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
