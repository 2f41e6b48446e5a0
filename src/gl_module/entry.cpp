// The one exported symbol of orientlab-gl.so: its table of sub-commands (gl_module_api.h).
#include "gl_module/gl_module_api.h"

#include "app/window.hpp"
#include "cli/commands.hpp"

extern "C" const orientlab_gl_module* orientlab_gl_module_table(void) {
  static const orientlab_gl_module table = {ORIENTLAB_GL_MODULE_ABI, run_window, run_render, run_golden};
  return &table;
}
