#include "app/panel_widgets.hpp"

#include <cfloat>
#include <cstdio>
#include <cstdint>
#include <algorithm>
#include <cstring>
#include <vector>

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

bool slider_deg(const char* label, double& radians, double min_deg, double max_deg) {
  // The value beside the slider (slider_value: inside, the coloured grab hid a digit), then the label.
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const float width = ImGui::CalcItemWidth();  // (SetNextItemWidth's, as for any widget)
  double deg = radians / kDeg;
  char id[80];
  std::snprintf(id, sizeof id, "##%s", label);
  const bool changed = slider_value(id, deg, min_deg, max_deg, "%+7.1f°", width);
  const char* hidden = std::strstr(label, "##");  // (ImGui's: what follows ## is not shown)
  if (const char* end = hidden ? hidden : label + std::strlen(label); end != label) {
    ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextUnformatted(label, end);
  }
  if (changed) radians = deg * kDeg;
  return changed;
}

bool slider_value(const char* id, double& v, double min, double max, const char* fmt, float width,
                  ImGuiSliderFlags flags) {
  char text[64], widest[64];
  std::snprintf(widest, sizeof widest, fmt, min);
  float tw = ImGui::CalcTextSize(widest).x;
  std::snprintf(widest, sizeof widest, fmt, max);
  tw = std::max(tw, ImGui::CalcTextSize(widest).x);
  const float gap = ImGui::GetStyle().ItemInnerSpacing.x;
  ImGui::SetNextItemWidth(std::max(width - tw - gap, ImGui::GetFrameHeight() * 2.0f));
  double copy = v;
  const bool changed = ImGui::SliderScalar(id, ImGuiDataType_Double, &copy, &min, &max, "", flags);
  if (changed) v = copy;
  ImGui::SameLine(0.0f, gap);
  std::snprintf(text, sizeof text, fmt, shown(v, fmt));
  ImGui::TextUnformatted(text);
  return changed;
}

bool drag_double(const char* label, double& v, float speed, double min, double max, const char* fmt) {
  double copy = shown(v, fmt);  // the stored value itself is only written by an edit
  if (!ImGui::DragScalar(label, ImGuiDataType_Double, &copy, speed, &min, &max, fmt)) return false;
  v = copy;
  return true;
}

bool drag_float3(const char* label, float v[3], float speed, float min, float max, const char* fmt) {
  float copy[3];
  for (int i = 0; i < 3; ++i) copy[i] = static_cast<float>(shown(v[i], fmt));
  if (!ImGui::DragFloat3(label, copy, speed, min, max, fmt)) return false;
  for (int i = 0; i < 3; ++i) v[i] = copy[i];
  return true;
}

namespace {

// snprintf of one conversion into a std::string, whatever its length.
template <class T>
std::string one(const std::string& spec, T value) {
  char small[128];
  const int n = std::snprintf(small, sizeof small, spec.c_str(), value);
  if (n < 0) return {};
  if (static_cast<std::size_t>(n) < sizeof small) return std::string(small, static_cast<std::size_t>(n));
  std::vector<char> big(static_cast<std::size_t>(n) + 1);
  std::snprintf(big.data(), big.size(), spec.c_str(), value);
  return std::string(big.data(), static_cast<std::size_t>(n));
}

// "-0.000", "  -0", "-0.0e+00" (then whatever follows): a minus sign, then a number whose
// mantissa has no non-zero digit.
bool negative_zero(const std::string& s) {
  std::size_t i = s.find_first_not_of(' ');
  if (i == std::string::npos || s[i] != '-') return false;
  bool digits = false;
  for (++i; i < s.size() && ((s[i] >= '0' && s[i] <= '9') || s[i] == '.'); ++i) {
    if (s[i] >= '1' && s[i] <= '9') return false;
    digits = digits || s[i] == '0';
  }
  return digits;  // "-inf", "-nan": no digits
}

}  // namespace

int vformat(char* out, std::size_t size, const char* fmt, va_list ap) {
  // Each conversion is formatted on its own (so a float's text can be checked and redone), in
  // the order and with the types printf would read them.
  std::string r;
  for (const char* p = fmt; *p != '\0';) {
    if (*p != '%') {
      r += *p++;
      continue;
    }
    if (p[1] == '%') {
      r += '%';
      p += 2;
      continue;
    }
    std::string spec = "%";
    ++p;
    while (*p != '\0' && std::strchr("-+ #0", *p) != nullptr) spec += *p++;
    auto number = [&] {  // width or precision: digits, or * from the arguments
      if (*p == '*') {
        spec += std::to_string(va_arg(ap, int));
        ++p;
      }
      while (*p >= '0' && *p <= '9') spec += *p++;
    };
    number();
    if (*p == '.') {
      spec += *p++;
      number();
    }
    std::string length;
    while (*p != '\0' && std::strchr("hljztL", *p) != nullptr) length += *p++;
    const char conv = *p;
    if (conv == '\0') break;
    ++p;
    spec += length;
    spec += conv;
    switch (conv) {
      case 'd': case 'i':
        if (length == "l") r += one(spec, va_arg(ap, long));
        else if (length == "ll") r += one(spec, va_arg(ap, long long));
        else if (length == "z") r += one(spec, va_arg(ap, std::size_t));
        else if (length == "j") r += one(spec, va_arg(ap, std::intmax_t));
        else if (length == "t") r += one(spec, va_arg(ap, std::ptrdiff_t));
        else r += one(spec, va_arg(ap, int));
        break;
      case 'u': case 'o': case 'x': case 'X':
        if (length == "l") r += one(spec, va_arg(ap, unsigned long));
        else if (length == "ll") r += one(spec, va_arg(ap, unsigned long long));
        else if (length == "z") r += one(spec, va_arg(ap, std::size_t));
        else if (length == "j") r += one(spec, va_arg(ap, std::uintmax_t));
        else if (length == "t") r += one(spec, va_arg(ap, std::ptrdiff_t));
        else r += one(spec, va_arg(ap, unsigned));
        break;
      case 'c': r += one(spec, va_arg(ap, int)); break;
      case 's': r += one(spec, va_arg(ap, const char*)); break;
      case 'p': r += one(spec, va_arg(ap, void*)); break;
      case 'f': case 'F': case 'e': case 'E': case 'g': case 'G': case 'a': case 'A': {
        if (length == "L") {
          r += one(spec, va_arg(ap, long double));
          break;
        }
        const double v = va_arg(ap, double);
        std::string t = one(spec, v);
        if (negative_zero(t)) t = one(spec, 0.0);
        r += t;
        break;
      }
      default: r += spec; break;  // not a conversion printf knows: shown as written
    }
  }
  if (size > 0) {
    const std::size_t n = std::min(r.size(), size - 1);
    std::memcpy(out, r.data(), n);
    out[n] = '\0';
  }
  return static_cast<int>(r.size());
}

double shown(double v, const char* fmt) {
  if (!(v < 0.0) || v < -1.0) return v;  // only a small negative can print as −0
  char raw[64];
  std::snprintf(raw, sizeof raw, fmt, v);
  return negative_zero(raw + std::strcspn(raw, "-0123456789")) ? 0.0 : v;
}

GimbalWording gimbal_wording(double distance_deg, double lock_deg, double near_deg, const char* lock_message) {
  GimbalWording w;
  if (distance_deg < kAtLockDeg) {
    w.line = lock_message;
    w.detail = "The outer and inner rings are coplanar: a₁ and a₃ now turn the airplane about the same axis.";
    w.color = kAlarm;
    w.at_lock = true;
  } else if (distance_deg <= lock_deg) {
    w.line = str("near gimbal lock (%.1f° from it)", distance_deg);
    w.detail = "The outer and inner rings are almost coplanar (highlighted): a₁ and a₃ turn the airplane about "
               "nearly the same axis, and the Euler rates race.";
    w.color = kAlarm;
  } else if (distance_deg <= near_deg) {
    w.line = str("approaching gimbal lock: a₂ is %.1f° from it", distance_deg);
    w.color = kWarn;
  } else {
    w.line = str("a₂ is %.1f° from gimbal lock", distance_deg);
    w.color = ImGui::GetCurrentContext() ? ImGui::GetStyleColorVec4(ImGuiCol_Text) : ImVec4(0, 0, 0, 1);
  }
  return w;
}

int format(char* out, std::size_t size, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  const int n = vformat(out, size, fmt, ap);
  va_end(ap);
  return n;
}

namespace {
std::string vstr(const char* fmt, va_list ap) {
  va_list again;
  va_copy(again, ap);
  char small[256];
  const int n = vformat(small, sizeof small, fmt, ap);
  std::string s;
  if (n >= 0 && static_cast<std::size_t>(n) < sizeof small) {
    s.assign(small, static_cast<std::size_t>(n));
  } else if (n >= 0) {
    std::vector<char> big(static_cast<std::size_t>(n) + 1);
    vformat(big.data(), big.size(), fmt, again);
    s.assign(big.data(), static_cast<std::size_t>(n));
  }
  va_end(again);
  return s;
}
}  // namespace

std::string str(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  std::string s = vstr(fmt, ap);
  va_end(ap);
  return s;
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
