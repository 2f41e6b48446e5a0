// Finds orientlab-gl.so where sys::module_candidates says modules are (beside the executable first),
// or at $ORIENTLAB_GL_MODULE, and runs one of its sub-commands.
#include "gl_module/loader.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "gl_module/gl_module_api.h"
#include "sys/dynamic_library.hpp"
#include "sys/module_path.hpp"

namespace gl_module {
namespace {

constexpr int kExitBadInput = 2;  // as cli::kExitUsage: the installation is not what it should be

std::vector<std::filesystem::path> candidates() {
  std::vector<std::filesystem::path> out = sys::module_candidates("orientlab-gl.so");
  if (const char* env = std::getenv("ORIENTLAB_GL_MODULE"); env != nullptr && *env != '\0') out.emplace_back(env);
  return out;
}

// The module's table, or nullptr after appending why each candidate failed to `tried`.
const orientlab_gl_module* load(std::string& tried) {
  for (const std::filesystem::path& candidate : candidates()) {
    const std::string where = candidate.string();
    try {
      sys::DynamicLibrary lib = sys::DynamicLibrary::open(where);
      decltype(&orientlab_gl_module_table) table_of = nullptr;
      if (!lib.bind("orientlab_gl_module_table", table_of)) {
        tried += "; " + where + ": not an orientlab GL module";
        continue;
      }
      const orientlab_gl_module* table = table_of();
      if (table == nullptr || table->abi != ORIENTLAB_GL_MODULE_ABI) {
        tried += "; " + where + ": module ABI " + std::to_string(table != nullptr ? table->abi : -1) + ", expected " +
                 std::to_string(ORIENTLAB_GL_MODULE_ABI) + " (rebuild it)";
        continue;
      }
      // Never closed: Mesa and GLFW keep threads and handlers inside it until the process exits.
      lib.keep_loaded();
      return table;
    } catch (const sys::LoadError& e) {
      tried += "; " + std::string(e.what());
    }
  }
  return nullptr;
}

int run(orientlab_gl_command orientlab_gl_module::*entry, const char* name, int argc, char** argv) {
  std::string tried;
  const orientlab_gl_module* module = load(tried);
  if (module == nullptr) {
    if (tried.empty()) tried = "; the executable's folder is unknown (no /proc/self/exe)";
    std::fprintf(stderr,
                 "orientlab %s: cannot load the module orientlab-gl.so (built beside orientlab; or set "
                 "ORIENTLAB_GL_MODULE to its path)%s\n",
                 name, tried.c_str());
    return kExitBadInput;
  }
  return (module->*entry)(argc, argv);
}

}  // namespace

int run_window(int argc, char** argv) { return run(&orientlab_gl_module::window, "window", argc, argv); }
int run_render(int argc, char** argv) { return run(&orientlab_gl_module::render, "render", argc, argv); }
int run_golden(int argc, char** argv) { return run(&orientlab_gl_module::golden, "golden", argc, argv); }

}  // namespace gl_module
