// The sub-commands that live in the module orientlab-gl.so (gl_module_api.h), as the executable's
// command table calls them: each finds and dlopens the module, then runs its entry point. A module
// that cannot be loaded is one line on stderr naming every path looked at, and exit status 2.
#pragma once

namespace gl_module {

int run_window(int argc, char** argv);
int run_render(int argc, char** argv);
int run_golden(int argc, char** argv);

}  // namespace gl_module
