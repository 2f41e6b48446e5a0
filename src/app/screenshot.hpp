#pragma once
// Screenshots: PNGs with the scene embedded, never overwriting, written in the background.
#include <ctime>
#include <filesystem>
#include <set>

#include "app/app_state.hpp"

namespace app {

// dir/orientlab-YYYYMMDD-HHMMSS.png, or -2, -3 … if that exists or is in `reserved`: a screenshot
// never overwrites.
std::filesystem::path next_screenshot_path(const std::filesystem::path& dir, std::time_t when,
                                           const std::set<std::filesystem::path>& reserved = {});
// Reports finished background writes (toast, screenshots_written); with wait, waits for all.
void collect_screenshot_writes(AppState& st, bool wait);
// Reads the current frame (the whole window with the UI, or just the 3D view) and writes it with
// the scene state embedded. Reports where it went (or why not) in a toast.
void take_screenshot(AppState& st, bool with_ui, const std::filesystem::path& explicit_path = {});

}  // namespace app
