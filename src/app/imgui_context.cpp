#include "app/imgui_context.hpp"

#include <stdexcept>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "render/gl.hpp"

namespace app {

ImGuiSession::ImGuiSession() : previous_(ImGui::GetCurrentContext()) {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;               // the layout is ours; nothing to remember per machine
  io.ConfigDragClickToInputText = true;   // a click on a number types into it (a drag still drags)
  if (!ImGui_ImplOpenGL3_Init(render::gl::kImGuiGlslVersion)) {
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous_);
    throw std::runtime_error("ImGui's OpenGL 3 backend failed to start");
  }
}

ImGuiSession::~ImGuiSession() {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
  ImGui::SetCurrentContext(previous_);
}

void ImGuiSession::make_current() const { ImGui::SetCurrentContext(context_); }

}  // namespace app
