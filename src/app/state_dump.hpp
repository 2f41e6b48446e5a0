#pragma once
// --print-state-on-quit and --state-file: the state tests check, as JSON.
#include <string>

#include "app/app_state.hpp"

namespace app {

std::string state_json(const AppState& st);
// --state-file: state_json written atomically (sys::write_file_atomically: a temporary beside the file,
// then renamed over it, so a reader never sees half a state). Throws std::runtime_error naming the option,
// the file and the OS's reason; the window then stops with that message and exit status 1.
void write_state_file(const AppState& st);

}  // namespace app
