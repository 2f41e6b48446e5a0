// The strict scene parser. Each JSON object is read through an ObjectReader that remembers which keys were
// asked for, so any other key is an error naming its path; every value is type- and range-checked here.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <unordered_set>

#include "scene/json.hpp"
#include "scene/limits.hpp"
#include "scene/orientation.hpp"
#include "scene/resolve.hpp"
#include "sys/files.hpp"
#include "sys/text.hpp"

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

// A string from the file, as messages quote it: short, escaped, in quotes.
std::string quote_token(std::string_view text) {
  std::string out(1, '"');  // appended, not "\"" + ...: GCC 12 warns wrongly (-Wrestrict) on that form
  out += sys::short_token(text);
  out += '"';
  return out;
}

class Context {
 public:
  explicit Context(std::string source) : source_(std::move(source)) {}
  // Every message is escaped as a whole: keys, values and file names from the input never reach the terminal
  // as control characters.
  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw ParseError(sys::escaped(source_ + ": " + (path.empty() ? "/" : path) + ": " + message));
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
      ctx_.fail(path(sys::short_token(key)), "unknown key (known here: " + list + ")");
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
  r.ctx().fail(r.path(key), "expected one of " + list + ", got " + quote_token(out));
}

void read_sequence(ObjectReader& r, const std::string& key, std::string& out) {
  read(r, key, out);
  if (!is_euler_sequence(out))
    r.ctx().fail(r.path(key), quote_token(out) + " is not an Euler sequence (one of xyz xzy yxz yzx zxy zyx xyx xzx yxy "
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
    ctx.fail(r.path("rep"), "unknown representation " + quote_token(o.rep) +
                                " (quat, quat-xyzw, matrix, axis-angle, rotvec or euler-SEQ with SEQ e.g. ZYX, zxz)");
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
    ctx.fail(r.path("rep"), "expected matrix, quat or euler-SEQ, got " + quote_token(in.rep));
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
    if (list->size() > kMaxGhosts)
      ctx.fail(r.path("orientations"), std::to_string(list->size()) + " ghosts, over the limit of " +
                                           std::to_string(kMaxGhosts));
    for (std::size_t i = 0; i < list->size(); ++i)
      g.orientations.push_back(orientation((*list)[i], r.path("orientations") + "/" + std::to_string(i), ctx));
  }
  if (const json* t = r.get("t")) {
    if (t->is_array() && t->size() + g.orientations.size() > kMaxGhosts)
      ctx.fail(r.path("t"), std::to_string(t->size() + g.orientations.size()) +
                                " ghosts (orientations and t together), over the limit of " + std::to_string(kMaxGhosts));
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
    if (points->size() > kMaxTrailPoints)
      ctx.fail(r.path("points"), std::to_string(points->size()) + " trail points, over the limit of " +
                                     std::to_string(kMaxTrailPoints));
    for (std::size_t i = 0; i < points->size(); ++i)
      t.points.push_back(vec3((*points)[i], r.path("points") + "/" + std::to_string(i), ctx));
  }
  read(r, "samples", t.samples, 2, 100000);
  r.finish();
  if (t.points.size() * std::size_t(t.samples) > kMaxTrailSamples)
    ctx.fail(r.path("samples"), std::to_string(t.points.size()) + " points x " + std::to_string(t.samples) +
                                    " samples, over the limit of " + std::to_string(kMaxTrailSamples) +
                                    " trail samples in all");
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
  read(r, "drawer", l.drawer);
  int enlarged = -2;
  read(r, "enlarged", enlarged, -1, 63);  // (past the step's tiles: all of them)
  if (enlarged >= -1) l.enlarged = enlarged;
  read(r, "view_only", l.view_only);
  r.finish();
  return l;
}

bool has_motion(const Scene& s) { return !std::holds_alternative<Orientation>(s.body); }

Scene scene_from(const json& j, const Context& ctx) {
  ObjectReader r(j, "", ctx);
  const json* format = r.get("format");
  if (format == nullptr) ctx.fail("/format", "missing (an orientlab scene starts with \"format\": \"orientlab-scene\")");
  if (!format->is_string() || format->get<std::string>() != kFormatName)
    ctx.fail("/format", "expected \"orientlab-scene\", got " + sys::short_token(format->dump()));
  const json* version = r.get("version");
  if (version == nullptr) ctx.fail("/version", "missing (this orientlab reads version 1)");
  if (!version->is_number_integer() || version->get<long long>() != kFormatVersion)
    ctx.fail("/version", "unsupported version " + sys::short_token(version->dump()) + " (this orientlab reads version 1)");

  Scene s;
  read(r, "width", s.width, 16, 8192);
  read(r, "height", s.height, 16, 8192);
  if (const json* bg = r.get("background")) {
    s.background = vec3(*bg, r.path("background"), ctx);
    for (double c : s.background)
      if (!(c >= 0 && c <= 1)) ctx.fail(r.path("background"), "expected colour components in [0, 1]");
  }
  read(r, "msaa", s.msaa, 0, 16);
  if (const std::string why = size_problem(s); !why.empty()) ctx.fail("/width", why);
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
  if (const auto* ig = std::get_if<Integration>(&s.body)) {
    // Finite numbers can still overflow over the run: the body would be drawn as nothing. (A run that stops
    // at gimbal lock throws here; the renderer reports that itself.)
    orient::Mat3<double> m{1.0};
    try {
      m = body_matrix(s.body);
    } catch (const std::invalid_argument&) {
    }
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        if (!std::isfinite(m[c][r]))
          ctx.fail("/integration", "the run overflows: after " + std::to_string(ig->steps) +
                                       " steps the body's map is not finite (take a smaller omega or dt)");
  }
  return s;
}

// nlohmann keeps the last of duplicated keys silently; a scene file with two "orientation"s is a mistake, so
// a parser callback tracks the path and rejects the second occurrence (a hash set per open object: linear in
// the number of keys). The same callback limits the nesting depth before the parser descends, so no deeper
// structure is ever built, walked or destroyed by recursion.
struct StructureCheck {
  struct Level {
    bool object;
    std::unordered_set<std::string> keys;
    std::string last_key;
    std::size_t index = 0;
  };
  std::vector<Level> levels;
  std::string path() const {
    std::string p;
    for (const auto& l : levels) {
      if (l.object) {
        if (!l.keys.empty()) (p += '/') += sys::short_token(l.last_key);
      } else {
        (p += '/') += std::to_string(l.index);
      }
    }
    return p;
  }
  void element_done() {
    if (!levels.empty() && !levels.back().object) ++levels.back().index;
  }
  void open(bool object, const Context& ctx) {
    if (levels.size() >= std::size_t(kMaxJsonDepth))
      ctx.fail(path(), "nested deeper than the limit of " + std::to_string(kMaxJsonDepth) + " arrays and objects");
    levels.push_back({object, {}, {}, 0});
  }
  void key(const std::string& key, const Context& ctx) {
    Level& l = levels.back();
    l.last_key = key;
    if (!l.keys.insert(key).second) ctx.fail(path(), "duplicate key");
  }
};

// nlohmann stops at a NUL byte as at the end of the text, so "{...}\0anything" would parse: the text must
// hold the document and nothing else.
void check_text(std::string_view text, const Context& ctx) {
  if (text.size() > kMaxSceneBytes)
    ctx.fail("", std::to_string(text.size()) + " bytes, over the limit of " + std::to_string(kMaxSceneBytes) +
                     " bytes for a scene");
  if (const auto nul = text.find('\0'); nul != std::string_view::npos)
    ctx.fail("", "a NUL byte at byte " + std::to_string(nul) + " (a scene is JSON text, nothing after it)");
}

json parse_json(std::string_view text, const std::string& source, const Context& ctx) {
  check_text(text, ctx);
  StructureCheck check;
  const json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: check.open(true, ctx); break;
      case json::parse_event_t::array_start: check.open(false, ctx); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        check.levels.pop_back();
        check.element_done();
        break;
      case json::parse_event_t::key: check.key(parsed.get<std::string>(), ctx); break;
      case json::parse_event_t::value: check.element_done(); break;
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), callback);
  } catch (const json::parse_error& e) {
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line L, column C: REASON"
    std::string what = e.what();
    if (const auto at = what.find("parse error at "); at != std::string::npos) what = what.substr(at + 15);
    throw ParseError(sys::escaped(source) + ": JSON syntax error at " + sys::short_token(what, 160));
  } catch (const json::out_of_range&) {  // a number beyond a double's range, e.g. 1e309 (nlohmann's 406)
    ctx.fail(check.path(), "a number out of the range of a double (at most about 1.8e308)");
  }
}

std::filesystem::path absolute_mesh(const std::string& mesh, const std::filesystem::path& base_dir) {
  std::filesystem::path p = mesh;
  if (p.is_relative()) p = base_dir / p;
  return p.lexically_normal();
}

// A relative path with no ".." part: it cannot leave the folder it is resolved in.
bool stays_below(const std::filesystem::path& p) {
  if (p.empty() || p.is_absolute() || p.has_root_name() || p.has_root_directory()) return false;
  for (const auto& part : p)
    if (part == "..") return false;
  return true;
}

}  // namespace

std::string size_problem(const Scene& s) {
  const long long pixels = 1LL * s.width * s.height;
  if (pixels > kMaxPixels)
    return std::to_string(s.width) + " x " + std::to_string(s.height) + " pixels, over the limit of " +
           std::to_string(kMaxPixels) + " pixels (width x height)";
  if (pixels * std::max(1, s.msaa) > kMaxSamples)
    return std::to_string(s.width) + " x " + std::to_string(s.height) + " pixels x " + std::to_string(s.msaa) +
           " msaa samples, over the limit of " + std::to_string(kMaxSamples) + " samples (width x height x msaa)";
  return {};
}

Scene parse_scene(std::string_view text, const std::string& source) {
  const Context ctx(source);
  return scene_from(parse_json(text, source, ctx), ctx);
}

Scene load_scene_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = sys::read_regular_file(path, kMaxSceneBytes, "the scene file");
  } catch (const sys::FileError& e) {
    throw ParseError(e.what());
  }
  Scene s = parse_scene(text, path.string());
  if (s.mesh != kBuiltinAirplane) {
    const std::filesystem::path mesh = absolute_mesh(s.mesh, std::filesystem::absolute(path).parent_path());
    std::error_code ec;
    if (!std::filesystem::exists(mesh, ec))
      throw ParseError(sys::escaped(path.string() + ": /mesh: no such OBJ file " + mesh.string()));
    if (!std::filesystem::is_regular_file(mesh, ec))  // a FIFO would block, a device never end
      throw ParseError(sys::escaped(path.string() + ": /mesh: " + mesh.string() + " is not a regular file"));
    s.mesh = mesh.string();
  }
  return s;
}

Scene parse_embedded_scene(std::string_view text, const std::filesystem::path& png) {
  const std::string source = png.string() + " (embedded scene)";
  Scene s = parse_scene(text, source);
  if (s.mesh == kBuiltinAirplane) return s;
  const Context ctx(source);
  if (!stays_below(s.mesh))
    ctx.fail("/mesh", quote_token(s.mesh) + ": a scene from a PNG may name only \"airplane\" or an OBJ file in the "
                      "PNG's own folder or below (a relative path without \"..\")");
  const std::filesystem::path dir = std::filesystem::absolute(png).parent_path();
  const std::filesystem::path mesh = absolute_mesh(s.mesh, dir);
  // A symbolic link inside the folder could still point out of it: the real path must stay below too.
  std::error_code mesh_error, dir_error, ec;
  const auto real_mesh = std::filesystem::canonical(mesh, mesh_error);
  const auto real_dir = std::filesystem::canonical(dir, dir_error);
  if (mesh_error || dir_error || !stays_below(real_mesh.lexically_relative(real_dir)))
    ctx.fail("/mesh", quote_token(s.mesh) + ": no such OBJ file in the PNG's folder or below");
  if (!std::filesystem::is_regular_file(real_mesh, ec))
    ctx.fail("/mesh", quote_token(s.mesh) + ": not a regular file");
  s.mesh = mesh.string();
  return s;
}

}  // namespace scene
