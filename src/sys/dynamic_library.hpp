// A shared library opened at run time (dlopen), for the dependencies that are too costly to link
// into every start of the calculator: OpenImageIO (through build/orientlab-image.so) and libOSMesa.
// Move-only; closes the library when destroyed unless keep_loaded() was called.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace sys {

struct LoadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class DynamicLibrary {
 public:
  // dlopen(path, RTLD_NOW | RTLD_LOCAL). Throws LoadError carrying dlerror()'s reason.
  static DynamicLibrary open(const std::string& path);

  DynamicLibrary(DynamicLibrary&& other) noexcept
      : handle_(std::exchange(other.handle_, nullptr)), path_(std::move(other.path_)) {}
  DynamicLibrary& operator=(DynamicLibrary&& other) noexcept;
  DynamicLibrary(const DynamicLibrary&) = delete;
  DynamicLibrary& operator=(const DynamicLibrary&) = delete;
  ~DynamicLibrary();

  // The entry point `name` as a function pointer of type F, or nullptr if the library lacks it.
  template <class F>
  F find(const char* name) const {
    return reinterpret_cast<F>(find_address(name));
  }
  // The same, into `out`; false if missing (for "all of these, or the next candidate").
  template <class F>
  bool bind(const char* name, F& out) const {
    out = find<F>(name);
    return out != nullptr;
  }
  // The same, or LoadError "PATH has no symbol NAME".
  template <class F>
  void require(const char* name, F& out) const {
    if (!bind(name, out)) throw LoadError(path_ + " has no symbol " + name);
  }

  // Never closes it: for libraries whose functions stay in use until exit (Mesa keeps threads).
  void keep_loaded() { handle_ = nullptr; }
  const std::string& path() const { return path_; }

 private:
  DynamicLibrary(void* handle, std::string path) : handle_(handle), path_(std::move(path)) {}
  void* find_address(const char* name) const;
  void* handle_;
  std::string path_;
};

}  // namespace sys
