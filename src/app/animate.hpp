#pragma once
// The model's clock (st.dt), and its commands that the app answers with a toast: what moves by itself
// (the lag, the fling, the gimbal-lock demo) advances in demo_model.cpp.
#include "app/app_state.hpp"

namespace app {

void update_animation(AppState& st);
void select_rep(AppState& st, Rep r);  // "stored as …"
void start_gimbal_demo(AppState& st);  // (selects the Euler angles first)

}  // namespace app
