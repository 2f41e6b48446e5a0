#include "app/ui_wrapping.hpp"

#include <algorithm>
#include <cfloat>

namespace app::ui {

void same_line_if_fits(float width, float spacing) {
  ImGui::SameLine(0.0f, spacing);
  if (ImGui::GetContentRegionAvail().x < width) ImGui::NewLine();  // (undoes the SameLine)
}

float checkbox_width(const char* label) {
  const ImGuiStyle& style = ImGui::GetStyle();
  return ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

void text_fitted(const std::string& line, std::string_view after) {
  const std::size_t at = line.find(after);
  if (at == std::string::npos || ImGui::CalcTextSize(line.c_str()).x <= ImGui::GetContentRegionAvail().x) {
    ImGui::TextUnformatted(line.c_str());
    return;
  }
  const std::size_t cut = at + after.size(), rest = line.find_first_not_of(' ', cut);
  if (rest == std::string::npos) {  // (nothing after it to move down)
    ImGui::TextUnformatted(line.c_str());
    return;
  }
  ImGui::TextUnformatted(line.c_str(), line.c_str() + cut);
  ImGui::TextUnformatted(("  " + line.substr(rest)).c_str());
}

std::string wrap_at_spaces(const ImFont* font, float size, float width, std::string_view text) {
  const auto wide = [&](const std::string& s) { return font->CalcTextSizeA(size, FLT_MAX, 0.0f, s.c_str()).x > width; };
  const auto wrap_line = [&](std::string_view given) {  // one line as given (no '\n' in it)
    std::string out, line;
    for (std::size_t k = 0; k < given.size();) {
      std::size_t w = k;
      while (w < given.size() && given[w] == ' ') ++w;  // the spaces before the next word
      const std::size_t e = std::min(given.find(' ', w), given.size());
      const std::string_view spaces = given.substr(k, w - k), word = given.substr(w, e - w);
      std::string candidate = line;
      candidate.append(spaces).append(word);
      if (line.find_first_not_of(' ') != std::string::npos && !word.empty() && wide(candidate)) {
        out.append(line).append("\n");
        line.assign(word);
      } else {
        line = std::move(candidate);
      }
      k = e;
    }
    return out + line;
  };
  std::string out;
  for (std::size_t start = 0;;) {
    const std::size_t nl = text.find('\n', start);
    out += wrap_line(text.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start));
    if (nl == std::string_view::npos) return out;
    out += '\n';
    start = nl + 1;
  }
}

}  // namespace app::ui
