// The model's commands the app answers with a toast, and its clock: what moves by itself (the lag,
// the fling, the gimbal-lock demo) advances by the frame's dt (demo_model.cpp).
#include "app/animate.hpp"

#include "app/app.hpp"

namespace app {

void update_animation(AppState& st) { st.model.step(st.dt, st.time); }

void select_rep(AppState& st, Rep r) {
  const bool off = (st.model.rep().rep() == Rep::Matrix && st.model.rep().orthonormality_error() > 1e-6) ||
                   (st.model.rep().rep() == Rep::Quaternion && std::abs(st.model.rep().quat_norm() - 1.0) > 1e-6);
  const std::string msg = st.model.select_rep(r);
  if (!msg.empty()) show_toast(st, msg, off ? 4.0 : 2.0);
}

void start_gimbal_demo(AppState& st) {
  const std::string msg = st.model.start_gimbal_demo();
  if (!msg.empty()) show_toast(st, msg, 2.0);
}

}  // namespace app
