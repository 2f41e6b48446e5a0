// SMOKE version: window + ImGui, to be replaced by the real app.
#include <cstdio>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/options.hpp"
#include "platform/glfw_window.hpp"

int run_window(int argc, char** argv) {
  app::Options o;
  try {
    o = app::parse_options(argc, argv);
  } catch (const app::OptionsError& e) {
    std::fprintf(stderr, "orientlab: %s\n", e.what());
    return 2;
  }
  if (o.help_shown) return 0;
  try {
    platform::GlfwWindow win({"orientlab", o.width.value_or(1280), o.height.value_or(720), o.fullscreen, o.vsync});
    ImGui::CreateContext();
    ImGui_ImplGlfw_InitForOpenGL(win.handle(), true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    long frame = 0;
    while (!win.should_close()) {
      glfwPollEvents();
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      ImGui::Begin("hello");
      ImGui::Text("%s", win.description().c_str());
      ImGui::End();
      ImGui::Render();
      int w, h;
      win.framebuffer_size(w, h);
      glViewport(0, 0, w, h);
      glClearColor(0.2f, 0.3f, 0.4f, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      win.swap_buffers();
      if (o.quit_after_frames >= 0 && ++frame >= o.quit_after_frames) break;
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  } catch (const platform::NoDisplayError& e) {
    std::fprintf(stderr, "orientlab: %s\n", e.what());
    return 2;
  }
  return 0;
}
