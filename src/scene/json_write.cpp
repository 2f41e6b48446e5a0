// The scene writer: every key, in the order of docs/scene-format.md, numbers in shortest round-trip form, short arrays
// on one line so an embedded scene stays readable (`oiiotool --info -v SHOT.png`).
#include <nlohmann/json.hpp>

#include "scene/json.hpp"

namespace scene {
namespace {

using ojson = nlohmann::ordered_json;

ojson to_json(const Vec3& v) { return ojson::array({v[0], v[1], v[2]}); }

ojson to_json(const Orientation& o) {
  return ojson{{"rep", o.rep}, {"value", o.value}, {"degrees", o.degrees}};
}

ojson to_json(const Interpolation& in) {
  return ojson{{"from", to_json(in.from)}, {"to", to_json(in.to)}, {"method", in.method},
               {"t", in.t},                {"shortest", in.shortest}, {"seq", in.seq}};
}

ojson to_json(const Integration& in) {
  return ojson{{"rep", in.rep},     {"omega", to_json(in.omega)}, {"degrees", in.degrees},
               {"dt", in.dt},       {"steps", in.steps},          {"renormalize", in.renormalize},
               {"frame", in.frame}};
}

ojson to_json(const Overlays& o) {
  ojson rings{{"show", o.gimbal_rings.show}};
  if (!o.gimbal_rings.sequence.empty()) rings["sequence"] = o.gimbal_rings.sequence;
  return ojson{{"grid", o.grid},         {"world_axes", o.world_axes}, {"body_axes", o.body_axes},
               {"gimbal_rings", rings},  {"ui_panel", o.ui_panel}};
}

ojson to_json(const Ghosts& g) {
  ojson list = ojson::array();
  for (const auto& o : g.orientations) list.push_back(to_json(o));
  return ojson{{"orientations", list}, {"t", g.t}, {"keys", g.keys}, {"opacity", g.opacity}};
}

ojson to_json(const Trails& t) {
  ojson points = ojson::array();
  for (const auto& p : t.points) points.push_back(to_json(p));
  return ojson{{"points", points}, {"samples", t.samples}};
}

bool is_flat(const ojson& j) {
  if (!j.is_array()) return false;
  for (const auto& e : j)
    if (e.is_structured()) return false;
  return true;
}

// Pretty print with 2-space indents, but arrays of plain values on one line.
void print(const ojson& j, int indent, std::string& out) {
  const std::string pad(std::size_t(indent + 2), ' ');
  if (is_flat(j) || j.empty() || !j.is_structured()) {
    if (!j.is_array()) {
      out += j.dump(-1, ' ', true);
      return;
    }
    out += "[";
    for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump(-1, ' ', true);
    out += "]";
    return;
  }
  const bool object = j.is_object();
  out += object ? "{\n" : "[\n";
  std::size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    out += pad;
    if (object) out += ojson(it.key()).dump(-1, ' ', true) + ": ";
    print(*it, indent + 2, out);
    out += i + 1 < j.size() ? ",\n" : "\n";
  }
  out += std::string(std::size_t(indent), ' ') + (object ? "}" : "]");
}

}  // namespace

std::string write_scene(const Scene& s) {
  ojson j{{"format", kFormatName}, {"version", kFormatVersion}, {"width", s.width}, {"height", s.height},
          {"background", to_json(s.background)}, {"msaa", s.msaa}, {"line_scale", s.line_scale}, {"mesh", s.mesh},
          {"camera", ojson{{"yaw", s.camera.yaw}, {"pitch", s.camera.pitch}, {"distance", s.camera.distance},
                           {"fov", s.camera.fov}}}};
  const auto* o = std::get_if<Orientation>(&s.body);
  if (o != nullptr && !s.lecture) j["orientation"] = to_json(*o);  // a lecture step sets the body itself
  if (const auto* in = std::get_if<Interpolation>(&s.body)) j["interpolation"] = to_json(*in);
  if (const auto* ig = std::get_if<Integration>(&s.body)) j["integration"] = to_json(*ig);
  j["overlays"] = to_json(s.overlays);
  j["ghosts"] = to_json(s.ghosts);
  j["trails"] = to_json(s.trails);
  if (s.lecture) {
    j["lecture"] = ojson{{"slide", s.lecture->slide}};
    if (s.lecture->time) j["lecture"]["time"] = *s.lecture->time;
    if (s.lecture->drawer) j["lecture"]["drawer"] = true;
    if (s.lecture->enlarged) j["lecture"]["enlarged"] = *s.lecture->enlarged;
    if (s.lecture->view_only) j["lecture"]["view_only"] = true;
  }
  std::string out;
  print(j, 0, out);
  return out + "\n";
}

}  // namespace scene
