// --print-state-on-quit: the final state as one JSON object on stdout — what the window tests
// check (the representation, its numbers, the body's axes, the gimbal status and the panel's
// message, the screenshots written), plus the scene state itself.
#include "app/state_dump.hpp"

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/panel_widgets.hpp"
#include "app/lecture/host.hpp"
#include "orient/euler_sequence.hpp"
#include "scene/json.hpp"
#include "sys/files.hpp"

namespace app {

std::string state_json(const AppState& st) {
  nlohmann::json j;
  j["rep"] = std::string(rep_short_name(st.model.rep().rep()));
  j["sequence"] = orient::to_string(st.model.rep().sequence());
  const orient::Mat3<double> body = st.model.rep().body_matrix();
  // Columns of the body matrix: where the nose (x), the left wing (y) and the fin (z) point.
  j["body_axes"] = {{"nose", {body[0][0], body[0][1], body[0][2]}},
                    {"left_wing", {body[1][0], body[1][1], body[1][2]}},
                    {"fin", {body[2][0], body[2][1], body[2][2]}}};
  const orient::Quat<double> q = st.model.rep().rotation();
  j["rotation_quat"] = {q.w, q.x, q.y, q.z};
  j["euler_angles_rad"] = {st.model.rep().euler().angles[0], st.model.rep().euler().angles[1], st.model.rep().euler().angles[2]};
  j["matrix_orthonormality_error"] = st.model.rep().orthonormality_error();
  j["quat_norm"] = st.model.rep().quat_norm();
  const GimbalStatus g = st.model.gimbal_status();
  j["gimbal"] = {{"distance_deg", g.distance_deg},
                 {"condition", std::isfinite(g.condition) ? nlohmann::json(g.condition) : nlohmann::json("inf")},
                 {"locked", g.euler && g.locked},
                 {"panel_message", g.euler && g.locked ? ui::gimbal_wording(g.distance_deg, kGimbalLockDisplayDeg,
                                                                             kGimbalNearDeg, kGimbalLockMessage).line
                                                       : std::string()}};
  const char* phases[] = {"idle", "into-lock", "turn-first", "turn-third", "locked"};
  j["gimbal_demo"] = phases[static_cast<int>(st.model.gimbal_demo().phase)];
  j["ui"] = {{"shown", st.show_ui},
             {"scale", st.ui_scale},
             {"view_width", st.layout.view_width},
             {"panel_width", st.layout.panel_width}};
  nlohmann::json switches = nlohmann::json::array();
  for (const RepSwitch& sw : st.model.rep_switches())
    switches.push_back({{"to", std::string(rep_short_name(sw.to))},
                        {"before", {sw.before.w, sw.before.x, sw.before.y, sw.before.z}},
                        {"after", {sw.after.w, sw.after.x, sw.after.y, sw.after.z}}});
  j["rep_switches"] = switches;
  j["frames"] = st.frame;
  const AppState::InputSeen& in = st.input_seen;
  j["input"] = {{"key_presses", in.key_presses},
                {"cursor", {in.cursor_x, in.cursor_y}},
                {"buttons", {in.buttons[0], in.buttons[1], in.buttons[2]}}};
  j["window"] = {{"in_parts", st.window_in_parts},
                 {"drawn_share", st.frame > 0 ? st.window_drawn_share / static_cast<double>(st.frame) : 0.0}};
  j["screenshots"] = st.screenshots_written;
  j["toast"] = st.time < st.toast.until ? st.toast.text : std::string();  // what the overlay shows now
  lecture::state(st, j);
  j["scene"] = nlohmann::json::parse(scene::write_scene(st.model.scene()));
  return j.dump(2);
}

void write_state_file(const AppState& st) {
  try {
    sys::write_file_atomically(st.options.state_file, state_json(st) + "\n", sys::Replace::yes);
  } catch (const sys::FileError& e) {
    throw std::runtime_error(std::string("--state-file: ") + e.what());
  }
}

}  // namespace app
