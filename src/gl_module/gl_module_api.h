// The C interface of the module build/orientlab-gl.so: the sub-commands that need OpenGL, a window
// system or ImGui — the interactive demo (`window`, also `orientlab` with no sub-command), `render`
// and `golden`.
//
// Why a module: GLFW, X11, EGL and ImGui cost the dynamic loader several ms at every process start,
// and the one-shot calculator (`orientlab convert ...`) must start in a few ms. So they are linked
// only into this MODULE library, which src/gl_module/loader.cpp dlopens when one of its sub-commands
// runs. Plain C types only, so the two sides never share a C++ ABI.
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

#define ORIENTLAB_GL_MODULE_ABI 1

#if defined(ORIENTLAB_GL_MODULE_EXPORT)
#define ORIENTLAB_GL_MODULE_API __attribute__((visibility("default")))
#else
#define ORIENTLAB_GL_MODULE_API
#endif

// A sub-command: argv[0] is its name (or the program's, for the window started without one);
// returns the process's exit status (0 ok, 1 a failure found, 2 bad input).
typedef int (*orientlab_gl_command)(int argc, char** argv);

typedef struct orientlab_gl_module {
  int abi;                       // ORIENTLAB_GL_MODULE_ABI of the module's build
  orientlab_gl_command window;   // the interactive demo
  orientlab_gl_command render;   // a scene offscreen to PNG
  orientlab_gl_command golden;   // golden-image check / update
} orientlab_gl_module;

// The module's table of entry points; the loader refuses a module whose abi differs from its own.
ORIENTLAB_GL_MODULE_API const orientlab_gl_module* orientlab_gl_module_table(void);

#ifdef __cplusplus
}
#endif
