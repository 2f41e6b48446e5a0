#include "app/ui_text.hpp"

#include <cstdarg>
#include <string>

#include "app/ui_colors.hpp"
#include "app/ui_wrapping.hpp"

namespace app::ui {

void heading(const char* text) {
  ImGui::Spacing();
  ImGui::TextColored(kAccent, "%s", text);
  ImGui::Separator();
}

void explain(const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, kMuted);
  // Wrapped at spaces only (ImGui's TextWrapped also breaks after '.': "0." / "25").
  const std::string wrapped =
      wrap_at_spaces(ImGui::GetFont(), ImGui::GetFontSize(), ImGui::GetContentRegionAvail().x, text);
  ImGui::TextUnformatted(wrapped.c_str());
  ImGui::PopStyleColor();
}

void formula(ImFont* mono, const char* text) {
  if (mono) ImGui::PushFont(mono);
  ImGui::PushStyleColor(ImGuiCol_Text, kAccent);
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
  if (mono) ImGui::PopFont();
}

void text(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  const std::string s = vstr(fmt, ap);
  va_end(ap);
  ImGui::TextUnformatted(s.c_str(), s.c_str() + s.size());
}

void text_colored(const ImVec4& color, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  const std::string s = vstr(fmt, ap);
  va_end(ap);
  ImGui::PushStyleColor(ImGuiCol_Text, color);
  ImGui::TextUnformatted(s.c_str(), s.c_str() + s.size());
  ImGui::PopStyleColor();
}

}  // namespace app::ui
