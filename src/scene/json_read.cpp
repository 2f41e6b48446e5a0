// The strict scene parser. Each JSON object is read through an ObjectReader that remembers which keys were
// asked for, so any other key is an error naming its path; every value is type- and range-checked here.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "scene/json.hpp"
#include "scene/orientation.hpp"

namespace scene {
namespace {

using nlohmann::json;

std::string type_name(const json& j) {
  if (j.is_number()) return "a number";
  if (j.is_boolean()) return "a boolean";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "an array";
  if (j.is_object()) return "an object";
  return "null";
}

class Context {
 public:
  explicit Context(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw ParseError(source_ + ": " + (path.empty() ? "/" : path) + ": " + message);
  }

 private:
  std::string source_;
};

// Reads one JSON object; finish() rejects keys nobody asked for.
class ObjectReader {
 public:
  ObjectReader(const json& j, std::string path, const Context& ctx) : j_(j), path_(std::move(path)), ctx_(ctx) {
    if (!j.is_object()) ctx.fail(path_, "expected an object, got " + type_name(j));
  }
  const json* get(const std::string& key) {
    known_.push_back(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  std::string path(const std::string& key) const { return path_ + "/" + key; }
  const Context& ctx() const { return ctx_; }
  void finish() const {
    for (const auto& [key, value] : j_.items()) {
      if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
      std::string list;
      for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
      ctx_.fail(path(key), "unknown key (known here: " + list + ")");
    }
  }

 private:
  const json& j_;
  std::string path_;
  const Context& ctx_;
  std::vector<std::string> known_;
};

double as_number(const json& j, const std::string& path, const Context& ctx) {
  if (!j.is_number()) ctx.fail(path, "expected a number, got " + type_name(j));
  return j.get<double>();
}

void read(ObjectReader& r, const std::string& key, bool& out) {
  if (const json* j = r.get(key)) {
    if (!j->is_boolean()) r.ctx().fail(r.path(key), "expected true or false, got " + type_name(*j));
    out = j->get<bool>();
  }
}

void read(ObjectReader& r, const std::string& key, std::string& out) {
  if (const json* j = r.get(key)) {
    if (!j->is_string()) r.ctx().fail(r.path(key), "expected a string, got " + type_name(*j));
    out = j->get<std::string>();
  }
}

void read(ObjectReader& r, const std::string& key, double& out, double lo, double hi) {
  if (const json* j = r.get(key)) {
    const double v = as_number(*j, r.path(key), r.ctx());
    if (!(v >= lo && v <= hi)) {
      std::ostringstream m;
      m << "expected a number in [" << lo << ", " << hi << "], got " << v;
      r.ctx().fail(r.path(key), m.str());
    }
    out = v;
  }
}

void read(ObjectReader& r, const std::string& key, int& out, int lo, int hi) {
  if (const json* j = r.get(key)) {
    if (!j->is_number_integer()) r.ctx().fail(r.path(key), "expected an integer, got " + type_name(*j));
    const auto v = j->get<long long>();
    if (v < lo || v > hi)
      r.ctx().fail(r.path(key), "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                    "], got " + std::to_string(v));
    out = int(v);
  }
}

std::vector<double> numbers(const json& j, const std::string& path, const Context& ctx) {
  if (!j.is_array()) ctx.fail(path, "expected an array of numbers, got " + type_name(j));
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(as_number(j[i], path + "/" + std::to_string(i), ctx));
  return out;
}

Vec3 vec3(const json& j, const std::string& path, const Context& ctx) {
  const auto v = numbers(j, path, ctx);
  if (v.size() != 3) ctx.fail(path, "expected 3 numbers, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

void read_choice(ObjectReader& r, const std::string& key, std::string& out, std::initializer_list<const char*> ok) {
  read(r, key, out);
  std::string list;
  for (const char* o : ok) {
    if (out == o) return;
    list += (list.empty() ? "" : ", ") + std::string(o);
  }
  r.ctx().fail(r.path(key), "expected one of " + list + ", got \"" + out + "\"");
}

void read_sequence(ObjectReader& r, const std::string& key, std::string& out) {
  read(r, key, out);
  if (!is_euler_sequence(out))
    r.ctx().fail(r.path(key), "\"" + out + "\" is not an Euler sequence (one of xyz xzy yxz yzx zxy zyx xyx xzx yxy "
                               "yzy zxz zyz; upper case intrinsic, lower case extrinsic)");
}

Orientation orientation(const json& j, const std::string& path, const Context& ctx) {
  ObjectReader r(j, path, ctx);
  Orientation o;
  const json* rep = r.get("rep");
  if (rep == nullptr) ctx.fail(path, "missing \"rep\" (quat, quat-xyzw, matrix, axis-angle, rotvec or euler-SEQ)");
  if (!rep->is_string()) ctx.fail(r.path("rep"), "expected a string, got " + type_name(*rep));
  o.rep = rep->get<std::string>();
  const std::size_t count = value_count(o.rep);
  if (count == 0)
    ctx.fail(r.path("rep"), "unknown representation \"" + o.rep +
                                "\" (quat, quat-xyzw, matrix, axis-angle, rotvec or euler-SEQ with SEQ e.g. ZYX, zxz)");
  const json* value = r.get("value");
  if (value == nullptr) ctx.fail(path, "missing \"value\" (" + std::to_string(count) + " numbers for " + o.rep + ")");
  o.value = numbers(*value, r.path("value"), ctx);
  if (o.value.size() != count)
    ctx.fail(r.path("value"), "expected " + std::to_string(count) + " numbers for " + o.rep + ", got " +
                                  std::to_string(o.value.size()));
  read(r, "degrees", o.degrees);
  r.finish();
  if (const std::string why = rotation_problem(o); !why.empty()) ctx.fail(r.path("value"), why);
  return o;
}

Interpolation interpolation(const json& j, const std::string& path, const Context& ctx) {
  ObjectReader r(j, path, ctx);
  Interpolation in;
  const json* from = r.get("from");
  const json* to = r.get("to");
  if (from == nullptr || to == nullptr) ctx.fail(path, "needs both keys \"from\" and \"to\"");
  in.from = orientation(*from, r.path("from"), ctx);
  in.to = orientation(*to, r.path("to"), ctx);
  read_choice(r, "method", in.method, {"slerp", "nlerp", "lerp", "matrix-lerp", "euler-lerp"});
  read(r, "t", in.t, 0.0, 1.0);
  read(r, "shortest", in.shortest);
  read_sequence(r, "seq", in.seq);
  r.finish();
  return in;
}

Integration integration(const json& j, const std::string& path, const Context& ctx) {
  ObjectReader r(j, path, ctx);
  Integration in;
  read(r, "rep", in.rep);
  if (in.rep != "matrix" && in.rep != "quat" && !(in.rep.rfind("euler-", 0) == 0 && is_euler_sequence(in.rep.substr(6))))
    ctx.fail(r.path("rep"), "expected matrix, quat or euler-SEQ, got \"" + in.rep + "\"");
  if (const json* w = r.get("omega")) in.omega = vec3(*w, r.path("omega"), ctx);
  read(r, "degrees", in.degrees);
  read(r, "dt", in.dt, 0.0, 1e6);
  if (!(in.dt > 0)) ctx.fail(r.path("dt"), "expected a positive time step");
  read(r, "steps", in.steps, 0, 1000000);
  read(r, "renormalize", in.renormalize);
  read_choice(r, "frame", in.frame, {"world", "body"});
  r.finish();
  return in;
}

Camera camera(const json& j, const std::string& path, const Context& ctx) {
  ObjectReader r(j, path, ctx);
  Camera c;
  read(r, "yaw", c.yaw, -3600, 3600);
  read(r, "pitch", c.pitch, -89.9, 89.9);
  read(r, "distance", c.distance, 1.05, 1000);
  read(r, "fov", c.fov, 1, 150);
  r.finish();
  return c;
}

Overlays overlays(const json& j, const std::string& path, const Context& ctx) {
  ObjectReader r(j, path, ctx);
  Overlays o;
  read(r, "grid", o.grid);
  read(r, "world_axes", o.world_axes);
  read(r, "body_axes", o.body_axes);
  if (const json* g = r.get("gimbal_rings")) {
    ObjectReader gr(*g, r.path("gimbal_rings"), ctx);
    read(gr, "show", o.gimbal_rings.show);
    if (gr.get("sequence") != nullptr) read_sequence(gr, "sequence", o.gimbal_rings.sequence);
    gr.finish();
  }
  read(r, "ui_panel", o.ui_panel);
  r.finish();
  return o;
}

Ghosts ghosts(const json& j, const std::string& path, const Context& ctx) {
  ObjectReader r(j, path, ctx);
  Ghosts g;
  if (const json* list = r.get("orientations")) {
    if (!list->is_array()) ctx.fail(r.path("orientations"), "expected an array of orientations, got " + type_name(*list));
    for (std::size_t i = 0; i < list->size(); ++i)
      g.orientations.push_back(orientation((*list)[i], r.path("orientations") + "/" + std::to_string(i), ctx));
  }
  if (const json* t = r.get("t")) {
    g.t = numbers(*t, r.path("t"), ctx);
    for (std::size_t i = 0; i < g.t.size(); ++i)
      if (!(g.t[i] >= 0 && g.t[i] <= 1)) ctx.fail(r.path("t") + "/" + std::to_string(i), "expected t in [0, 1]");
  }
  read(r, "keys", g.keys);
  read(r, "opacity", g.opacity, 0.0, 1.0);
  r.finish();
  return g;
}

Trails trails(const json& j, const std::string& path, const Context& ctx) {
  ObjectReader r(j, path, ctx);
  Trails t;
  if (const json* points = r.get("points")) {
    if (!points->is_array()) ctx.fail(r.path("points"), "expected an array of [x, y, z] points, got " + type_name(*points));
    for (std::size_t i = 0; i < points->size(); ++i)
      t.points.push_back(vec3((*points)[i], r.path("points") + "/" + std::to_string(i), ctx));
  }
  read(r, "samples", t.samples, 2, 100000);
  r.finish();
  return t;
}

LectureStep lecture_step(const json& j, const std::string& path, const Context& ctx) {
  ObjectReader r(j, path, ctx);
  LectureStep l;
  if (!j.contains("slide")) ctx.fail(path, "missing \"slide\" (1-based, as the window's --slide)");
  read(r, "slide", l.slide, 1, 999);  // the app checks it against its lecture's length
  double time = -1;
  read(r, "time", time, 0.0, 600.0);
  if (time >= 0) l.time = time;
  r.finish();
  return l;
}

bool has_motion(const Scene& s) { return !std::holds_alternative<Orientation>(s.body); }

Scene scene_from(const json& j, const Context& ctx) {
  ObjectReader r(j, "", ctx);
  const json* format = r.get("format");
  if (format == nullptr) ctx.fail("/format", "missing (an orientlab scene starts with \"format\": \"orientlab-scene\")");
  if (!format->is_string() || format->get<std::string>() != kFormatName)
    ctx.fail("/format", "expected \"orientlab-scene\", got " + format->dump());
  const json* version = r.get("version");
  if (version == nullptr) ctx.fail("/version", "missing (this orientlab reads version 1)");
  if (!version->is_number_integer() || version->get<long long>() != kFormatVersion)
    ctx.fail("/version", "unsupported version " + version->dump() + " (this orientlab reads version 1)");

  Scene s;
  read(r, "width", s.width, 16, 8192);
  read(r, "height", s.height, 16, 8192);
  if (const json* bg = r.get("background")) {
    s.background = vec3(*bg, r.path("background"), ctx);
    for (double c : s.background)
      if (!(c >= 0 && c <= 1)) ctx.fail(r.path("background"), "expected colour components in [0, 1]");
  }
  read(r, "msaa", s.msaa, 0, 16);
  read(r, "line_scale", s.line_scale, 0.25, 8.0);
  read(r, "mesh", s.mesh);
  if (s.mesh.empty()) ctx.fail("/mesh", "expected \"airplane\" or the path of an OBJ file, got \"\"");
  if (const json* c = r.get("camera")) s.camera = camera(*c, "/camera", ctx);

  const json* o = r.get("orientation");
  const json* in = r.get("interpolation");
  const json* ig = r.get("integration");
  if (int(o != nullptr) + int(in != nullptr) + int(ig != nullptr) > 1)
    ctx.fail(in != nullptr && o != nullptr ? "/interpolation" : "/integration",
             "give one of \"orientation\", \"interpolation\" and \"integration\": each defines the body's transform");
  if (o != nullptr) s.body = orientation(*o, "/orientation", ctx);
  if (in != nullptr) s.body = interpolation(*in, "/interpolation", ctx);
  if (ig != nullptr) s.body = integration(*ig, "/integration", ctx);

  if (const json* ov = r.get("overlays")) s.overlays = overlays(*ov, "/overlays", ctx);
  if (const json* g = r.get("ghosts")) s.ghosts = ghosts(*g, "/ghosts", ctx);
  if (const json* t = r.get("trails")) s.trails = trails(*t, "/trails", ctx);
  if (const json* l = r.get("lecture")) {
    s.lecture = lecture_step(*l, "/lecture", ctx);
    for (const char* body : {"orientation", "interpolation", "integration"})
      if (j.contains(body))
        ctx.fail(std::string("/") + body,
                 std::string("a \"lecture\" step sets the body itself: leave out \"") + body + "\"");
    if (!s.ghosts.orientations.empty() || !s.ghosts.t.empty() || s.ghosts.keys || !s.trails.points.empty())
      ctx.fail(s.trails.points.empty() ? "/ghosts" : "/trails",
               "a \"lecture\" step draws its view's own ghosts and trails");
  }
  r.finish();

  if (!s.ghosts.t.empty() && !has_motion(s))
    ctx.fail("/ghosts/t", "ghosts along t need an \"interpolation\" or \"integration\"");
  if (s.ghosts.keys && !std::holds_alternative<Interpolation>(s.body))
    ctx.fail("/ghosts/keys", "key ghosts need an \"interpolation\"");
  if (!s.trails.points.empty() && !has_motion(s))
    ctx.fail("/trails/points", "trails need an \"interpolation\" or \"integration\" to follow");
  return s;
}

// nlohmann keeps the last of duplicated keys silently; a scene file with two "orientation"s is a mistake, so
// a parser callback tracks the path and rejects the second occurrence.
struct DuplicateKeyCheck {
  struct Level {
    bool object;
    std::vector<std::string> keys;
    std::size_t index = 0;
  };
  std::vector<Level> levels;
  std::string path() const {
    std::string p;
    for (const auto& l : levels) {
      if (l.object) {
        if (!l.keys.empty()) p += "/" + l.keys.back();
      } else {
        p += "/" + std::to_string(l.index);
      }
    }
    return p;
  }
  void element_done() {
    if (!levels.empty() && !levels.back().object) ++levels.back().index;
  }
};

}  // namespace

Scene parse_scene(std::string_view text, const std::string& source) {
  const Context ctx(source);
  DuplicateKeyCheck dup;
  const json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: dup.levels.push_back({true, {}}); break;
      case json::parse_event_t::array_start: dup.levels.push_back({false, {}}); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        dup.levels.pop_back();
        dup.element_done();
        break;
      case json::parse_event_t::key: {
        auto& keys = dup.levels.back().keys;
        const auto key = parsed.get<std::string>();
        if (std::find(keys.begin(), keys.end(), key) != keys.end()) {
          keys.push_back(key);
          ctx.fail(dup.path(), "duplicate key");
        }
        keys.push_back(key);
        break;
      }
      case json::parse_event_t::value: dup.element_done(); break;
    }
    return true;
  };
  json j;
  try {
    j = json::parse(text.begin(), text.end(), callback);
  } catch (const json::parse_error& e) {
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line L, column C: REASON"
    std::string what = e.what();
    if (const auto at = what.find("parse error at "); at != std::string::npos) what = what.substr(at + 15);
    throw ParseError(source + ": JSON syntax error at " + what);
  }
  return scene_from(j, ctx);
}

Scene load_scene_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path.string() + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ParseError(path.string() + ": cannot read the scene file");
  Scene s = parse_scene(text.str(), path.string());
  if (s.mesh != kBuiltinAirplane) {
    std::filesystem::path mesh = s.mesh;
    if (mesh.is_relative()) mesh = std::filesystem::absolute(path).parent_path() / mesh;
    mesh = mesh.lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(mesh, ec))
      throw ParseError(path.string() + ": /mesh: no such OBJ file " + mesh.string());
    s.mesh = mesh.string();
  }
  return s;
}

}  // namespace scene
