#pragma once
// The sub-commands of `orientlab`, one declaration each; main.cpp's table points at them.
// Each takes argv[0] = the sub-command's name and returns an exit status from cli/command.hpp.

// The calculator (headless, double precision): src/cli/{convert,interpolate,integrate,compare}.cpp
int run_convert(int argc, char** argv);
int run_interpolate(int argc, char** argv);
int run_integrate(int argc, char** argv);
int run_compare(int argc, char** argv);
// The lecture's operations: src/cli/{compose,rotate,inverse,between,mean,align}.cpp
int run_compose(int argc, char** argv);
int run_rotate(int argc, char** argv);
int run_inverse(int argc, char** argv);
int run_between(int argc, char** argv);
int run_mean(int argc, char** argv);
int run_align(int argc, char** argv);

// Offscreen images, no display needed: src/cli/render.cpp, src/cli/golden.cpp. Built into the module
// orientlab-gl.so, which build/orientlab runs them through (src/gl_module).
int run_render(int argc, char** argv);
int run_golden(int argc, char** argv);
