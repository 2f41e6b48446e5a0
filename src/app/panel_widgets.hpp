#pragma once
// Small ImGui helpers shared by the panels: headings, explainer text, formulas, degree sliders.
#include <cstdarg>
#include <cstddef>
#include <string>
#include <string_view>

#include <imgui.h>

namespace app::ui {

inline const ImVec4 kAccent{0.10f, 0.32f, 0.75f, 1.0f};
inline const ImVec4 kWarn{0.85f, 0.45f, 0.00f, 1.0f};
inline const ImVec4 kAlarm{0.80f, 0.08f, 0.08f, 1.0f};
inline const ImVec4 kMuted{0.35f, 0.35f, 0.40f, 1.0f};
inline const ImVec4 kAxis[3] = {{0.80f, 0.15f, 0.15f, 1.0f}, {0.10f, 0.55f, 0.15f, 1.0f}, {0.15f, 0.30f, 0.85f, 1.0f}};

void heading(const char* text);              // accent-coloured title with a rule under it
void explain(const char* text);              // short wrapped explainer text, muted
void formula(ImFont* mono, const char* text);  // a formula line in the accent colour
// A slider in degrees for an angle stored in radians; returns true when edited.
bool slider_deg(const char* label, double& radians, double min_deg, double max_deg);
// A slider whose value is written beside it, not inside it: inside, the grab sits on the text and
// hides a digit wherever the value puts it (the steps/s, t and h sliders on a projector). `width`
// covers both; the slider keeps one width while the value changes (it is sized for the widest text,
// that of min or max). `fmt` formats the value as a double.
bool slider_value(const char* id, double& v, double min, double max, const char* fmt, float width,
                  ImGuiSliderFlags flags = 0);
bool drag_double(const char* label, double& v, float speed, double min, double max, const char* fmt);

// The panel's number formatting: printf, except that a floating-point value that rounds to zero
// prints without a minus sign — "0.000" (or "+0.000" under the + flag), never "-0.000", which
// would read as a real sign on a projector (a −1e-17 from a rotation that is exactly 0 on paper).
// Every number the panel and the tile captions show goes through these.
#define ORIENTLAB_PRINTF(f, a) __attribute__((format(printf, f, a)))
int vformat(char* out, std::size_t size, const char* fmt, va_list ap);
int format(char* out, std::size_t size, const char* fmt, ...) ORIENTLAB_PRINTF(3, 4);
std::string str(const char* fmt, ...) ORIENTLAB_PRINTF(1, 2);
void text(const char* fmt, ...) ORIENTLAB_PRINTF(1, 2);                            // ImGui::Text
void text_colored(const ImVec4& color, const char* fmt, ...) ORIENTLAB_PRINTF(2, 3);  // ImGui::TextColored
// For ImGui's own widgets (sliders, drags), which format their value themselves: v, or +0 when
// `fmt` (the widget's format, one floating-point conversion) would print v as a negative zero.
// Show a copy and write it back only when the widget reports an edit.
double shown(double v, const char* fmt);
// What the panel says about the middle angle's distance to its singular value. "gimbal lock: one
// degree of freedom lost" only at the lock itself (closer than kAtLockDeg, which prints as 0.0°);
// within `lock_deg` (where the rings are highlighted) "near gimbal lock (0.6° from it)"; within
// `near_deg` "approaching"; beyond, the plain distance.
inline constexpr double kAtLockDeg = 0.05;
struct GimbalWording {
  std::string line, detail;  // detail: a sentence under the line (empty far from the lock)
  ImVec4 color;
  bool at_lock = false;
};
GimbalWording gimbal_wording(double distance_deg, double lock_deg, double near_deg, const char* lock_message);
bool drag_float3(const char* label, float v[3], float speed, float min, float max, const char* fmt);  // ImGui::DragFloat3

// ImGui::SameLine() if an item `width` wide still fits on this row, else nothing (it goes on the
// next): a narrow panel (a 1024 px projector) wraps a row of widgets rather than cutting it off.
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
