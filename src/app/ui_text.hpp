#pragma once
// The panels' text: headings, explainer text, formulas, and printf-formatted lines (numbers
// normalised first: number_text.hpp).
#include <imgui.h>

#include "app/number_text.hpp"

namespace app::ui {

void heading(const char* text);                // accent-coloured title with a rule under it
void explain(const char* text);                // short wrapped explainer text, muted
void formula(ImFont* mono, const char* text);  // a formula line in the accent colour
void text(const char* fmt, ...) ORIENTLAB_PRINTF(1, 2);                              // ImGui::Text
void text_colored(const ImVec4& color, const char* fmt, ...) ORIENTLAB_PRINTF(2, 3);  // ImGui::TextColored

}  // namespace app::ui
