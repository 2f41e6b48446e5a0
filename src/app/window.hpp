#pragma once
// `orientlab` / `orientlab window [OPTIONS]`: the interactive demo. Exit 0, or 2 for bad
// options or no display (with a one-line error pointing to `orientlab render` and `xvfb-run`).
int run_window(int argc, char** argv);
