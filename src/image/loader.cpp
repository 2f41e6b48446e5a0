// Finds and dlopens build/orientlab-image.so the first time an image function is called.
// Look-up order: the module folders of sys::module_candidates (beside the executable, then
// <exe dir>/../lib/orientlab/), then $ORIENTLAB_IMAGE_PLUGIN.
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "image/image.hpp"
#include "image/plugin_api.h"
#include "sys/dynamic_library.hpp"
#include "sys/files.hpp"
#include "sys/module_path.hpp"
#include "sys/text.hpp"

namespace image {
namespace {

struct Plugin {
  decltype(&orientlab_image_abi) abi = nullptr;
  decltype(&orientlab_image_encode_png) encode_png = nullptr;
  decltype(&orientlab_image_decode_png) decode_png = nullptr;
  decltype(&orientlab_image_free) free = nullptr;
  decltype(&orientlab_image_compare) compare = nullptr;
  decltype(&orientlab_image_encode_gif) encode_gif = nullptr;
  decltype(&orientlab_image_read_gif) read_gif = nullptr;
};

Plugin load_plugin() {
  std::string tried;
  for (const auto& candidate : plugin_candidates()) {
    try {
      sys::DynamicLibrary lib = sys::DynamicLibrary::open(candidate.string());
      Plugin p;
      if (!lib.bind("orientlab_image_abi", p.abi) || !lib.bind("orientlab_image_encode_png", p.encode_png) ||
          !lib.bind("orientlab_image_decode_png", p.decode_png) || !lib.bind("orientlab_image_free", p.free) ||
          !lib.bind("orientlab_image_compare", p.compare) || !lib.bind("orientlab_image_encode_gif", p.encode_gif) ||
          !lib.bind("orientlab_image_read_gif", p.read_gif)) {
        tried += "\n  " + candidate.string() + ": not an orientlab image plugin (missing symbols)";
        continue;  // closed by lib's destructor
      }
      if (p.abi() != ORIENTLAB_IMAGE_ABI) {
        tried += "\n  " + candidate.string() + ": plugin ABI " + std::to_string(p.abi()) + ", expected " +
                 std::to_string(ORIENTLAB_IMAGE_ABI) + " (rebuild it)";
        continue;
      }
      lib.keep_loaded();  // its functions are used for the life of the process
      return p;
    } catch (const sys::LoadError& e) {
      tried += "\n  " + candidate.string() + ": " + e.what();
    }
  }
  throw Error("cannot load the image plugin orientlab-image.so (it is built beside orientlab and installed "
              "in lib/orientlab/; or set ORIENTLAB_IMAGE_PLUGIN to its path). Tried:" + tried);
}

const Plugin& plugin() {
  // Loaded once; a failure is retried on the next call so the message is given every time.
  static std::mutex mutex;
  static std::unique_ptr<Plugin> loaded;
  std::lock_guard lock(mutex);
  if (!loaded) loaded = std::make_unique<Plugin>(load_plugin());
  return *loaded;
}

void check_size(const pixels::Rgba8Image& img, const std::string& what) {
  if (img.width <= 0 || img.height <= 0 || !img.size_matches())
    throw Error(what + ": image buffer does not match its size " + std::to_string(img.width) + "x" +
                std::to_string(img.height));
}

}  // namespace

std::vector<std::filesystem::path> plugin_candidates() {
  std::vector<std::filesystem::path> out = sys::module_candidates("orientlab-image.so");
  if (const char* env = std::getenv("ORIENTLAB_IMAGE_PLUGIN"); env != nullptr && *env != '\0') out.emplace_back(env);
  return out;
}

std::string encode_png(const pixels::Rgba8Image& img, const std::string& scene_json) {
  const Plugin& p = plugin();
  char err[1024] = {};
  unsigned char* bytes = nullptr;
  std::size_t size = 0;
  // An empty scene means none: the PNG then has no "orientlab:scene" attribute at all.
  if (!p.encode_png(img.width, img.height, img.rgba.data(), scene_json.empty() ? nullptr : scene_json.c_str(),
                    &bytes, &size, err, sizeof err))
    throw Error(err);
  std::string out(reinterpret_cast<const char*>(bytes), size);
  p.free(bytes);
  return out;
}

void write_png(const std::filesystem::path& path, const pixels::Rgba8Image& img, const std::string& scene_json,
               Overwrite overwrite) {
  check_size(img, path.string());
  std::string bytes;
  try {
    bytes = encode_png(img, scene_json);
  } catch (const Error& e) {  // no plugin, or it cannot encode: not the file system's doing
    throw Error(sys::escaped(path.string()) + ": " + e.what());
  }
  try {
    sys::write_file_atomically(path, bytes, overwrite == Overwrite::yes ? sys::Replace::yes : sys::Replace::no);
  } catch (const sys::FileError& e) {
    throw WriteError(e.what());
  }
}

Png decode_png(std::string_view bytes, const std::string& name) {
  const Plugin& p = plugin();
  char err[1024] = {};
  int w = 0, h = 0;
  unsigned char* rgba = nullptr;
  char* json = nullptr;
  if (!p.decode_png(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), name.c_str(), &w, &h, &rgba,
                    &json, err, sizeof err))
    throw Error(sys::escaped(err));
  Png out;
  out.image.width = w;
  out.image.height = h;
  out.image.rgba.assign(rgba, rgba + std::size_t(w) * std::size_t(h) * 4);
  if (json != nullptr) out.scene_json = std::string(json);
  p.free(rgba);
  p.free(json);
  return out;
}

// Opened once and checked through that descriptor (sys::read_regular_file: a regular file within the limit, or
// an error without blocking), then decoded from memory: nothing can swap the file between check and read.
Png read_png(const std::filesystem::path& path) {
  std::string bytes;
  try {
    bytes = sys::read_regular_file(path, kMaxPngBytes, "a PNG file");
  } catch (const sys::FileError& e) {
    throw Error(e.what());
  }
  return decode_png(bytes, path.string());
}

// An encoded GIF read back from its scratch file: its frames are at most 1 GiB (cli::check_animation), and a
// palette image is smaller than its RGBA frames.
constexpr std::uintmax_t kMaxGifBytes = std::uintmax_t(2) << 30;

void write_gif(const std::filesystem::path& path, const Animation& animation, const std::string& scene_json,
               const std::filesystem::path& scene_path, Overwrite overwrite) {
  if (animation.frames.empty()) throw Error(path.string() + ": an animation needs at least one frame");
  if (!(animation.fps >= 1 && animation.fps <= 100))
    throw Error(path.string() + ": frame rate " + std::to_string(animation.fps) + " is outside 1 ... 100");
  const pixels::Rgba8Image& first = animation.frames.front();
  std::vector<std::uint8_t> all;
  all.reserve(first.rgba.size() * animation.frames.size());
  for (const pixels::Rgba8Image& f : animation.frames) {
    check_size(f, path.string());
    if (f.width != first.width || f.height != first.height)
      throw Error(path.string() + ": the animation's frames differ in size");
    all.insert(all.end(), f.rgba.begin(), f.rgba.end());
  }
  // Encoded into a scratch file (OpenImageIO's GIF writer knows no memory target), ours so that a signal
  // removes it too; a failure there is the file system's, not bad input.
  std::string gif;
  try {
    const sys::ScratchFile scratch("orientlab-gif");
    char err[1024] = {};
    if (!plugin().encode_gif(first.width, first.height, int(animation.frames.size()), all.data(),
                             int(animation.fps), scratch.path().c_str(), err, sizeof err))
      throw WriteError(sys::escaped(path.string()) + ": " + err);
    gif = sys::read_regular_file(scratch.path(), kMaxGifBytes, "the encoded GIF");
  } catch (const sys::FileError& e) {
    throw WriteError(sys::escaped(path.string()) + ": " + e.what());
  }
  // The scene first, so a GIF never stands without it; a scene this call created is removed again if the GIF
  // cannot follow (one it replaced under --force stays: it still belongs to the GIF that stays).
  const auto replace = overwrite == Overwrite::yes ? sys::Replace::yes : sys::Replace::no;
  std::error_code ec;
  const bool scene_existed = std::filesystem::exists(scene_path, ec);
  try {
    if (!scene_json.empty()) sys::write_file_atomically(scene_path, scene_json, replace);
    try {
      sys::write_file_atomically(path, gif, replace);
    } catch (const sys::FileError&) {
      if (!scene_json.empty() && !scene_existed) std::filesystem::remove(scene_path, ec);
      throw;
    }
  } catch (const sys::FileError& e) {
    throw WriteError(e.what());
  }
}

Animation read_gif(const std::filesystem::path& path) {
  const Plugin& p = plugin();
  char err[1024] = {};
  int w = 0, h = 0, n = 0;
  unsigned char* rgba = nullptr;
  Animation out;
  if (!p.read_gif(path.c_str(), &w, &h, &n, &rgba, &out.fps, &out.loops, err, sizeof err)) throw Error(err);
  const std::size_t frame_bytes = std::size_t(w) * std::size_t(h) * 4;
  for (int i = 0; i < n; ++i)
    out.frames.push_back(pixels::Rgba8Image{w, h, std::vector<std::uint8_t>(rgba + frame_bytes * i, rgba + frame_bytes * (i + 1))});
  p.free(rgba);
  return out;
}

Comparison compare(const pixels::Rgba8Image& a, const pixels::Rgba8Image& b, float failthresh, float warnthresh) {
  check_size(a, "expected image");
  check_size(b, "actual image");
  if (a.width != b.width || a.height != b.height)
    throw Error("image sizes differ: expected " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                ", actual " + std::to_string(b.width) + "x" + std::to_string(b.height));
  orientlab_compare_result r{};
  char err[1024] = {};
  if (!plugin().compare(a.width, a.height, a.rgba.data(), b.rgba.data(), failthresh, warnthresh, &r, err,
                        sizeof err))
    throw Error(err);
  return Comparison{r.mean_error, r.rms_error, r.psnr, r.max_error, r.max_x, r.max_y, r.max_c, r.n_warn, r.n_fail};
}

pixels::Rgba8Image difference_picture(const pixels::Rgba8Image& expected, const pixels::Rgba8Image& actual, float failthresh, float warnthresh) {
  if (expected.width != actual.width || expected.height != actual.height)
    throw Error("difference picture: image sizes differ");
  pixels::Rgba8Image out{expected.width, expected.height, std::vector<std::uint8_t>(expected.rgba.size())};
  for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
    int largest = 0;
    for (int c = 0; c < 4; ++c) largest = std::max(largest, std::abs(int(expected.rgba[i + c]) - int(actual.rgba[i + c])));
    const float d = float(largest) / 255.0f;
    const auto grey = std::uint8_t((expected.rgba[i] + expected.rgba[i + 1] + expected.rgba[i + 2]) / 3 / 3);
    std::uint8_t* o = &out.rgba[i];
    if (d > failthresh) o[0] = 255, o[1] = 40, o[2] = 40;
    else if (d > warnthresh) o[0] = 255, o[1] = 220, o[2] = 0;
    else o[0] = o[1] = o[2] = grey;
    o[3] = 255;
  }
  return out;
}

}  // namespace image
