// The scene parser: defaults, every error path (message names the key path), and write/parse round trips.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "scene/json.hpp"

namespace {

using scene::parse_scene;
using scene::ParseError;

std::string with(const std::string& body) {
  return R"({"format": "orientlab-scene", "version": 1)" + std::string(body.empty() ? "" : ", ") + body + "}";
}

// The message parse_scene throws for `text`, or "" if it parses.
std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "scene.json");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_ERROR(text, expected) EXPECT_EQ(error_of(text), expected)
#define EXPECT_ERROR_HAS(text, part) EXPECT_NE(error_of(text).find(part), std::string::npos) << error_of(text)

TEST(SceneJson, MinimalSceneTakesTheDocumentedDefaults) {
  const scene::Scene s = parse_scene(with(""), "scene.json");
  EXPECT_EQ(s, scene::Scene{});
  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 480);
  EXPECT_EQ(s.mesh, "airplane");
  ASSERT_TRUE(std::holds_alternative<scene::Orientation>(s.body));
  EXPECT_EQ(std::get<scene::Orientation>(s.body).rep, "quat");
  EXPECT_TRUE(s.overlays.grid);
  EXPECT_FALSE(s.overlays.gimbal_rings.show);
  EXPECT_FALSE(s.overlays.ui_panel);
}

TEST(SceneJson, ReadsTheIssueExample) {
  const auto s = parse_scene(with(R"("orientation": {"rep": "euler-ZYX", "value": [30, 90, 10], "degrees": true})"), "x");
  const auto& o = std::get<scene::Orientation>(s.body);
  EXPECT_EQ(o.rep, "euler-ZYX");
  EXPECT_EQ(o.value, (std::vector<double>{30, 90, 10}));
  EXPECT_TRUE(o.degrees);
}

TEST(SceneJson, FormatAndVersionAreRequired) {
  EXPECT_ERROR("{}", "scene.json: /format: missing (an orientlab scene starts with \"format\": \"orientlab-scene\")");
  EXPECT_ERROR(R"({"format": "other", "version": 1})", "scene.json: /format: expected \"orientlab-scene\", got \"other\"");
  EXPECT_ERROR(R"({"format": 3, "version": 1})", "scene.json: /format: expected \"orientlab-scene\", got 3");
  EXPECT_ERROR(R"({"format": "orientlab-scene"})", "scene.json: /version: missing (this orientlab reads version 1)");
  EXPECT_ERROR(R"({"format": "orientlab-scene", "version": 2})",
               "scene.json: /version: unsupported version 2 (this orientlab reads version 1)");
  EXPECT_ERROR(R"({"format": "orientlab-scene", "version": "1"})",
               "scene.json: /version: unsupported version \"1\" (this orientlab reads version 1)");
  EXPECT_ERROR("[1, 2]", "scene.json: /: expected an object, got an array");
}

TEST(SceneJson, SyntaxErrorsNameLineAndColumn) {
  const std::string e = error_of("{\n  \"format\": \"orientlab-scene\",\n  \"version\": 1,,\n}");
  EXPECT_NE(e.find("scene.json: JSON syntax error at line 3, column"), std::string::npos) << e;
  EXPECT_NE(error_of("").find("scene.json: JSON syntax error at line 1, column 1"), std::string::npos) << error_of("");
}

TEST(SceneJson, UnknownKeysAreErrorsWithTheirPath) {
  EXPECT_ERROR_HAS(with(R"("colour": [1, 1, 1])"), "scene.json: /colour: unknown key (known here: format, version, width");
  EXPECT_ERROR_HAS(with(R"("camera": {"yow": 3})"), "scene.json: /camera/yow: unknown key (known here: yaw, pitch, distance, fov)");
  EXPECT_ERROR_HAS(with(R"("orientation": {"rep": "quat", "value": [1, 0, 0, 0], "deg": true})"), "scene.json: /orientation/deg: unknown key");
  EXPECT_ERROR_HAS(with(R"("overlays": {"gimbal_rings": {"on": true}})"), "scene.json: /overlays/gimbal_rings/on: unknown key");
  EXPECT_ERROR_HAS(with(R"("ghosts": {"alpha": 0.5})"), "scene.json: /ghosts/alpha: unknown key");
  EXPECT_ERROR_HAS(with(R"("trails": {"point": [1, 0, 0]})"), "scene.json: /trails/point: unknown key");
  EXPECT_ERROR_HAS(with(R"("integration": {"step": 3})"), "scene.json: /integration/step: unknown key");
  EXPECT_ERROR_HAS(with(R"("interpolation": {"from": {"rep": "quat", "value": [1, 0, 0, 0]}, "to": {"rep": "quat", "value": [1, 0, 0, 0]}, "beta": 0.5})"),
                   "scene.json: /interpolation/beta: unknown key");
}

TEST(SceneJson, DuplicateKeysAreErrors) {
  EXPECT_ERROR(with(R"("width": 100, "width": 200)"), "scene.json: /width: duplicate key");
  EXPECT_ERROR(with(R"("ghosts": {"orientations": [{"rep": "quat", "rep": "quat", "value": [1, 0, 0, 0]}]})"),
               "scene.json: /ghosts/orientations/0/rep: duplicate key");
  EXPECT_ERROR(with(R"("trails": {"points": [[1, 0, 0], [0, 1, 0]]}, "camera": {"fov": 30, "fov": 40})"),
               "scene.json: /camera/fov: duplicate key");
}

TEST(SceneJson, WrongTypesNameThePath) {
  EXPECT_ERROR(with(R"("width": "640")"), "scene.json: /width: expected an integer, got a string");
  EXPECT_ERROR(with(R"("width": 640.5)"), "scene.json: /width: expected an integer, got a number");
  EXPECT_ERROR(with(R"("mesh": 3)"), "scene.json: /mesh: expected a string, got a number");
  EXPECT_ERROR(with(R"("camera": [1, 2])"), "scene.json: /camera: expected an object, got an array");
  EXPECT_ERROR(with(R"("camera": {"yaw": true})"), "scene.json: /camera/yaw: expected a number, got a boolean");
  EXPECT_ERROR(with(R"("overlays": {"grid": 1})"), "scene.json: /overlays/grid: expected true or false, got a number");
  EXPECT_ERROR(with(R"("overlays": {"ui_panel": null})"), "scene.json: /overlays/ui_panel: expected true or false, got null");
  EXPECT_ERROR(with(R"("background": [1, "a", 1])"), "scene.json: /background/1: expected a number, got a string");
  EXPECT_ERROR(with(R"("background": [1, 1])"), "scene.json: /background: expected 3 numbers, got 2");
  EXPECT_ERROR(with(R"("orientation": {"rep": "quat", "value": "1 0 0 0"})"),
               "scene.json: /orientation/value: expected an array of numbers, got a string");
  EXPECT_ERROR(with(R"("orientation": {"rep": 4, "value": [1, 0, 0, 0]})"), "scene.json: /orientation/rep: expected a string, got a number");
  EXPECT_ERROR(with(R"("ghosts": {"orientations": {}})"), "scene.json: /ghosts/orientations: expected an array of orientations, got an object");
  EXPECT_ERROR(with(R"("trails": {"points": [[1, 0]]})"), "scene.json: /trails/points/0: expected 3 numbers, got 2");
  EXPECT_ERROR(with(R"("trails": {"points": 1})"), "scene.json: /trails/points: expected an array of [x, y, z] points, got a number");
}

TEST(SceneJson, OutOfRangeNumbers) {
  EXPECT_ERROR(with(R"("width": 0)"), "scene.json: /width: expected an integer in [16, 8192], got 0");
  EXPECT_ERROR(with(R"("height": 100000)"), "scene.json: /height: expected an integer in [16, 8192], got 100000");
  EXPECT_ERROR(with(R"("msaa": 32)"), "scene.json: /msaa: expected an integer in [0, 16], got 32");
  EXPECT_ERROR(with(R"("line_scale": 0)"), "scene.json: /line_scale: expected a number in [0.25, 8], got 0");
  EXPECT_ERROR(with(R"("background": [1, 2, 1])"), "scene.json: /background: expected colour components in [0, 1]");
  EXPECT_ERROR(with(R"("camera": {"pitch": 90})"), "scene.json: /camera/pitch: expected a number in [-89.9, 89.9], got 90");
  EXPECT_ERROR(with(R"("camera": {"distance": 1})"), "scene.json: /camera/distance: expected a number in [1.05, 1000], got 1");
  EXPECT_ERROR(with(R"("ghosts": {"opacity": 2})"), "scene.json: /ghosts/opacity: expected a number in [0, 1], got 2");
  EXPECT_ERROR(with(R"("mesh": "")"), "scene.json: /mesh: expected \"airplane\" or the path of an OBJ file, got \"\"");
  EXPECT_ERROR(with(R"("trails": {"samples": 1})"), "scene.json: /trails/samples: expected an integer in [2, 100000], got 1");
}

TEST(SceneJson, OrientationValueCountsPerRepresentation) {
  EXPECT_ERROR(with(R"("orientation": {"rep": "euler-ZYX", "value": [30, 90, 10, 5]})"),
               "scene.json: /orientation/value: expected 3 numbers for euler-ZYX, got 4");
  EXPECT_ERROR(with(R"("orientation": {"rep": "quat", "value": [1, 0, 0]})"),
               "scene.json: /orientation/value: expected 4 numbers for quat, got 3");
  EXPECT_ERROR(with(R"("orientation": {"rep": "matrix", "value": [1, 0, 0, 0, 1, 0, 0, 0]})"),
               "scene.json: /orientation/value: expected 9 numbers for matrix, got 8");
  EXPECT_ERROR(with(R"("orientation": {"rep": "axis-angle", "value": [0, 0, 1]})"),
               "scene.json: /orientation/value: expected 4 numbers for axis-angle, got 3");
  EXPECT_ERROR(with(R"("orientation": {"rep": "rotvec", "value": [0, 0, 1, 0]})"),
               "scene.json: /orientation/value: expected 3 numbers for rotvec, got 4");
  EXPECT_ERROR(with(R"("orientation": {"rep": "quat-xyzw", "value": []})"),
               "scene.json: /orientation/value: expected 4 numbers for quat-xyzw, got 0");
}

TEST(SceneJson, UnknownRepresentationsAndSequences) {
  EXPECT_ERROR_HAS(with(R"("orientation": {"rep": "euler", "value": [1, 2, 3]})"),
                   "scene.json: /orientation/rep: unknown representation \"euler\"");
  EXPECT_ERROR_HAS(with(R"("orientation": {"rep": "euler-Zyx", "value": [1, 2, 3]})"),
                   "scene.json: /orientation/rep: unknown representation \"euler-Zyx\"");
  EXPECT_ERROR_HAS(with(R"("orientation": {"rep": "euler-XXY", "value": [1, 2, 3]})"), "unknown representation");
  EXPECT_ERROR_HAS(with(R"("orientation": {"value": [1, 2, 3]})"), "scene.json: /orientation: missing \"rep\"");
  EXPECT_ERROR_HAS(with(R"("orientation": {"rep": "quat"})"), "scene.json: /orientation: missing \"value\" (4 numbers for quat)");
  EXPECT_ERROR_HAS(with(R"("overlays": {"gimbal_rings": {"show": true, "sequence": "zyy"}})"),
                   "scene.json: /overlays/gimbal_rings/sequence: \"zyy\" is not an Euler sequence");
}

TEST(SceneJson, InvalidRotationsAreErrors) {
  EXPECT_ERROR_HAS(with(R"("orientation": {"rep": "quat", "value": [0, 0, 0, 0]})"), "scene.json: /orientation/value: ");
  EXPECT_ERROR_HAS(with(R"("orientation": {"rep": "matrix", "value": [1, 0, 0, 0, 1, 0, 0, 0, 2]})"),
                   "scene.json: /orientation/value: matrix is not a rotation");
  EXPECT_ERROR_HAS(with(R"("orientation": {"rep": "matrix", "value": [1, 0, 0, 0, 1, 0, 0, 0, -1]})"),
                   "scene.json: /orientation/value: ");
  EXPECT_ERROR_HAS(with(R"("orientation": {"rep": "axis-angle", "value": [0, 0, 0, 30]})"), "scene.json: /orientation/value: ");
  EXPECT_ERROR_HAS(with(R"("ghosts": {"orientations": [{"rep": "quat", "value": [1, 0, 0, 0]}, {"rep": "quat-xyzw", "value": [0, 0, 0, 0]}]})"),
                   "scene.json: /ghosts/orientations/1/value: ");
  // A zero axis with a zero angle is the identity, as in the calculator.
  EXPECT_EQ(error_of(with(R"("orientation": {"rep": "axis-angle", "value": [0, 0, 0, 0]})")), "");
}

TEST(SceneJson, BodyIsExactlyOneOfOrientationInterpolationIntegration) {
  const std::string o = R"("orientation": {"rep": "quat", "value": [1, 0, 0, 0]})";
  const std::string in = R"("interpolation": {"from": {"rep": "quat", "value": [1, 0, 0, 0]}, "to": {"rep": "rotvec", "value": [0, 0, 90]}})";
  EXPECT_ERROR_HAS(with(o + ", " + in), "scene.json: /interpolation: give one of \"orientation\", \"interpolation\" and \"integration\"");
  EXPECT_ERROR_HAS(with(o + R"(, "integration": {})"), "scene.json: /integration: give one of");
  EXPECT_ERROR_HAS(with(R"("interpolation": {"from": {"rep": "quat", "value": [1, 0, 0, 0]}})"),
                   "scene.json: /interpolation: needs both keys \"from\" and \"to\"");
}

TEST(SceneJson, InterpolationAndIntegrationChecks) {
  const std::string keys = R"("from": {"rep": "quat", "value": [1, 0, 0, 0]}, "to": {"rep": "rotvec", "value": [0, 0, 90]})";
  const auto s = parse_scene(with(R"("interpolation": {)" + keys + R"(, "method": "matrix-lerp", "t": 0.25})"), "x");
  const auto& in = std::get<scene::Interpolation>(s.body);
  EXPECT_EQ(in.method, "matrix-lerp");
  EXPECT_EQ(in.t, 0.25);
  EXPECT_TRUE(in.shortest);
  EXPECT_EQ(in.seq, "ZYX");
  EXPECT_ERROR_HAS(with(R"("interpolation": {)" + keys + R"(, "method": "squad"})"),
                   "scene.json: /interpolation/method: expected one of slerp, nlerp, lerp, matrix-lerp, euler-lerp, got \"squad\"");
  EXPECT_ERROR(with(R"("interpolation": {)" + keys + R"(, "t": 1.5})"), "scene.json: /interpolation/t: expected a number in [0, 1], got 1.5");
  EXPECT_ERROR_HAS(with(R"("interpolation": {)" + keys + R"(, "seq": "abc"})"), "scene.json: /interpolation/seq: \"abc\" is not an Euler sequence");
  EXPECT_ERROR_HAS(with(R"("interpolation": {"from": {"rep": "quat", "value": [0, 0, 0, 0]}, "to": {"rep": "quat", "value": [1, 0, 0, 0]}})"),
                   "scene.json: /interpolation/from/value: ");

  const auto i = std::get<scene::Integration>(parse_scene(with(R"("integration": {"rep": "euler-zxz", "steps": 7})"), "x").body);
  EXPECT_EQ(i.rep, "euler-zxz");
  EXPECT_EQ(i.steps, 7);
  EXPECT_ERROR(with(R"("integration": {"rep": "axis-angle"})"),
               "scene.json: /integration/rep: expected matrix, quat or euler-SEQ, got \"axis-angle\"");
  EXPECT_ERROR(with(R"("integration": {"dt": 0})"), "scene.json: /integration/dt: expected a positive time step");
  EXPECT_ERROR(with(R"("integration": {"steps": -1})"), "scene.json: /integration/steps: expected an integer in [0, 1000000], got -1");
  EXPECT_ERROR(with(R"("integration": {"omega": [1, 2]})"), "scene.json: /integration/omega: expected 3 numbers, got 2");
  EXPECT_ERROR_HAS(with(R"("integration": {"frame": "camera"})"), "scene.json: /integration/frame: expected one of world, body, got \"camera\"");
}

TEST(SceneJson, GhostsAndTrailsNeedMotionWhereTheyFollowIt) {
  EXPECT_ERROR(with(R"("ghosts": {"t": [0.5]})"), "scene.json: /ghosts/t: ghosts along t need an \"interpolation\" or \"integration\"");
  EXPECT_ERROR(with(R"("ghosts": {"keys": true})"), "scene.json: /ghosts/keys: key ghosts need an \"interpolation\"");
  EXPECT_ERROR(with(R"("trails": {"points": [[1, 0, 0]]})"), "scene.json: /trails/points: trails need an \"interpolation\" or \"integration\" to follow");
  EXPECT_ERROR(with(R"("integration": {}, "ghosts": {"t": [0.5, 2]})"), "scene.json: /ghosts/t/1: expected t in [0, 1]");
  EXPECT_EQ(error_of(with(R"("integration": {}, "ghosts": {"t": [0.5]}, "trails": {"points": [[1, 0, 0]]})")), "");
}

scene::Scene busy_scene() {
  scene::Scene s;
  s.width = 300;
  s.height = 200;
  s.background = {0.1, 0.2, 0.30000000000000004};
  s.msaa = 8;
  s.mesh = "/tmp/some mesh.obj";
  s.camera = {12.5, -30, 7, 50};
  scene::Interpolation in;
  in.from = {"euler-zxz", {10, 20, 30}, true};
  in.to = {"matrix", {0, -1, 0, 1, 0, 0, 0, 0, 1}, false};
  in.method = "euler-lerp";
  in.t = 0.1;
  in.shortest = false;
  in.seq = "xyx";
  s.body = in;
  s.overlays = {false, false, true, {true, "XYZ"}, true};
  s.ghosts.orientations = {{"rotvec", {0.1, 0.2, 0.3}, false}, {"quat-xyzw", {0, 0, 1, 1}, true}};
  s.ghosts.t = {0, 1.0 / 3.0, 1};
  s.ghosts.keys = true;
  s.ghosts.opacity = 0.45;
  s.trails.points = {{1, 0, 0}, {0, 0.5, 1e-17}};
  s.trails.samples = 17;
  return s;
}

TEST(SceneJson, WriterRoundTrips) {
  const scene::Scene defaults;
  EXPECT_EQ(parse_scene(scene::write_scene(defaults), "w"), defaults);
  const scene::Scene busy = busy_scene();
  EXPECT_EQ(parse_scene(scene::write_scene(busy), "w"), busy);
  scene::Scene integrating;
  integrating.body = scene::Integration{"euler-ZXZ", {1, 2, 3}, false, 0.001, 5000, true, "body"};
  integrating.line_scale = 0.9574;  // (a window at UI scale 95.74 %)
  EXPECT_EQ(parse_scene(scene::write_scene(integrating), "w"), integrating);
  // Writing is canonical: the text of a parsed, rewritten scene is a fixed point.
  const std::string text = scene::write_scene(busy);
  EXPECT_EQ(scene::write_scene(parse_scene(text, "w")), text);
}

TEST(SceneJson, WriterIsReadable) {
  const std::string text = scene::write_scene(scene::Scene{});
  EXPECT_NE(text.find("\"format\": \"orientlab-scene\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"value\": [1.0, 0.0, 0.0, 0.0]"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(SceneJson, LoadResolvesRelativeMeshPaths) {
  const auto dir = std::filesystem::temp_directory_path() / ("orientlab-scene-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "meshes");
  std::ofstream(dir / "meshes" / "cube.obj") << "v 0 0 0\n";
  std::ofstream(dir / "ok.json") << with(R"("mesh": "meshes/cube.obj")");
  std::ofstream(dir / "missing.json") << with(R"("mesh": "meshes/nope.obj")");
  EXPECT_EQ(scene::load_scene_file(dir / "ok.json").mesh, (dir / "meshes" / "cube.obj").string());
  try {
    scene::load_scene_file(dir / "missing.json");
    ADD_FAILURE() << "no error for a missing mesh";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json: /mesh: no such OBJ file"), std::string::npos) << e.what();
  }
  try {
    scene::load_scene_file(dir / "absent.json");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.json: cannot open the scene file"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

namespace {

TEST(SceneJson, LectureStepIsReadStrictly) {
  const scene::Scene s = parse_scene(with(R"("lecture": {"slide": 12, "time": 1.5})"), "scene.json");
  ASSERT_TRUE(s.lecture.has_value());
  EXPECT_EQ(s.lecture->slide, 12);
  EXPECT_EQ(s.lecture->time, 1.5);
  EXPECT_FALSE(parse_scene(with(R"("lecture": {"slide": 3})"), "scene.json").lecture->time.has_value());
  EXPECT_FALSE(parse_scene(with(""), "scene.json").lecture.has_value());
  EXPECT_ERROR(with(R"("lecture": {"slide": 3, "slides": 4})"),
               "scene.json: /lecture/slides: unknown key (known here: slide, time, drawer, enlarged, view_only)");
  // The drawer and an enlarged tile (a screenshot taken with them replays with them); absent: as the step opens.
  const scene::Scene d =
      parse_scene(with(R"("lecture": {"slide": 13, "drawer": true, "enlarged": 2, "view_only": true})"), "scene.json");
  EXPECT_TRUE(d.lecture->drawer);
  EXPECT_TRUE(d.lecture->view_only);
  EXPECT_FALSE(s.lecture->view_only);
  EXPECT_EQ(d.lecture->enlarged, 2);
  EXPECT_FALSE(s.lecture->drawer);
  EXPECT_FALSE(s.lecture->enlarged.has_value());
  EXPECT_EQ(parse_scene(write_scene(d), "again.json"), d) << "written and read back";
  EXPECT_ERROR(with(R"("lecture": {"slide": 3, "enlarged": -2})"),
               "scene.json: /lecture/enlarged: expected an integer in [-1, 63], got -2");
  EXPECT_ERROR(with(R"("lecture": {"slide": 0})"), "scene.json: /lecture/slide: expected an integer in [1, 999], got 0");
  EXPECT_ERROR(with(R"("lecture": {"slide": "3"})"), "scene.json: /lecture/slide: expected an integer, got a string");
  EXPECT_ERROR(with(R"("lecture": {"time": 2})"), "scene.json: /lecture: missing \"slide\" (1-based, as the window's --slide)");
  EXPECT_ERROR(with(R"("lecture": {"slide": 3, "time": -1})"),
               "scene.json: /lecture/time: expected a number in [0, 600], got -1");
  EXPECT_ERROR(with(R"("lecture": 3)"), "scene.json: /lecture: expected an object, got a number");
  EXPECT_ERROR(with(R"("lecture": {"slide": 3}, "orientation": {"rep": "quat", "value": [1, 0, 0, 0]})"),
               "scene.json: /orientation: a \"lecture\" step sets the body itself: leave out \"orientation\"");
  EXPECT_ERROR_HAS(with(R"("lecture": {"slide": 3}, "ghosts": {"orientations": [{"rep": "quat", "value": [1, 0, 0, 0]}]})"),
                   "/ghosts: a \"lecture\" step draws its view's own ghosts and trails");
}

TEST(SceneJson, LectureStepRoundTrips) {
  scene::Scene s;
  s.width = 1280;
  s.height = 720;
  s.overlays.ui_panel = true;
  s.lecture = scene::LectureStep{5, 3.25, false, std::nullopt};
  const std::string text = scene::write_scene(s);
  EXPECT_EQ(text.find("\"orientation\""), std::string::npos) << "the slide sets the body: " << text;
  EXPECT_EQ(parse_scene(text, "w"), s);
  s.lecture->time.reset();
  EXPECT_EQ(parse_scene(scene::write_scene(s), "w"), s);
}

}  // namespace
