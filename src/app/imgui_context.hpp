#pragma once
// One ImGui context with ImGui's OpenGL 3 backend, set up as the window and every offscreen frame
// use it, and torn down (the backend, then the context) when it goes; the context current before
// is made current again. A GL context must be current for its whole life.
struct ImGuiContext;

namespace app {

class ImGuiSession {
 public:
  ImGuiSession();  // throws std::runtime_error if the OpenGL 3 backend does not start
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
  void make_current() const;

 private:
  ImGuiContext* previous_;
  ImGuiContext* context_;
};

}  // namespace app
