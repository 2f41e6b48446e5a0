#pragma once
// Rows that fit the panel: widgets wrapped onto the next row, a long line broken after its label,
// text broken at spaces only. A narrow panel (a 1024 px projector) wraps rather than cuts off.
#include <string>
#include <string_view>

#include <imgui.h>

namespace app::ui {

// ImGui::SameLine() if an item `width` wide still fits on this row, else nothing (it goes on the next).
void same_line_if_fits(float width, float spacing = -1.0f);  // (spacing as ImGui::SameLine's)
float checkbox_width(const char* label);  // a checkbox with its label, as ImGui lays it out

// `line` as one row if it fits the panel, else broken after `after` (e.g. "q v q⁻¹ =" / "  (+0.000, …)"):
// a 1024 px projector's panel cut a quaternion's last component off.
void text_fitted(const std::string& line, std::string_view after);

// `text` with its lines broken at spaces only, each at most `width` wide in `font` at `size` (a word
// wider stays whole on its own line). ImGui's own wrapping also breaks after '.' and ',', which
// splits numbers on a projector ("+0." / "50"). Runs of spaces are kept inside a line and dropped
// at a break; a no-break space (U+00A0) holds a formula together ("‖q‖ = 1").
std::string wrap_at_spaces(const ImFont* font, float size, float width, std::string_view text);

}  // namespace app::ui
