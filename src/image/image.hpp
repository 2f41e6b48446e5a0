#pragma once
// PNG files with the scene embedded, and image comparison — through the OpenImageIO plugin
// build/orientlab-image.so, loaded on first use (see plugin_api.h for why). Nothing here links OIIO.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "pixels/rgba8_image.hpp"

namespace image {

// Any failure: a missing plugin, an unreadable/corrupt file, an existing output. The message names the file.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// A write that failed (a full disk, no permission, a file that appeared meanwhile): not bad input.
struct WriteError : Error {
  using Error::Error;
};

struct Png {
  pixels::Rgba8Image image;
  std::optional<std::string> scene_json;  // the "orientlab:scene" attribute, if the file has one
};

enum class Overwrite { no, yes };

// The largest PNG file read_png reads; its header may claim at most ORIENTLAB_IMAGE_MAX_PIXELS (4096 x 4096).
inline constexpr std::uintmax_t kMaxPngBytes = std::uintmax_t(256) << 20;

// The PNG file's bytes (scene_json as in write_png), for writers of their own (sys::write_file_atomically).
std::string encode_png(const pixels::Rgba8Image& img, const std::string& scene_json);

// Atomic and checked (sys::write_file_atomically; a failed write of the file is a WriteError): a temporary file beside `path`, fsync'ed, then put in
// place; a full disk or a signal leaves nothing behind. With Overwrite::no an existing `path` is an error and
// stays untouched. An empty scene_json writes no "orientlab:scene" attribute. Only regular files are read.
void write_png(const std::filesystem::path& path, const pixels::Rgba8Image& img, const std::string& scene_json,
               Overwrite overwrite);
// A regular file of at most kMaxPngBytes, opened once and checked through that descriptor (a FIFO, device,
// directory or a symlink to one is refused without blocking), then decoded from its bytes.
Png read_png(const std::filesystem::path& path);
// A PNG's bytes (read_png's second half; `name` is for messages).
Png decode_png(std::string_view bytes, const std::string& name);

// An animated GIF: its frames (all one size), frame rate and loop count (0: forever; -1: none given; written
// GIFs always loop forever: OpenImageIO 2.4's writer knows no other count).
struct Animation {
  std::vector<pixels::Rgba8Image> frames;
  double fps = 0;
  int loops = -1;  // read only
};
// One GIF through OpenImageIO's GIF writer (a palette per frame, dithered), atomic and with `overwrite` as
// write_png. A GIF keeps no scene, so a non-empty scene_json goes to scene_path beside it, atomically as well.
// fps: 1 ... 100 (GIF keeps a delay in 1/100 s). Throws Error (frames of different sizes, none, a failed write).
void write_gif(const std::filesystem::path& path, const Animation& animation, const std::string& scene_json,
               const std::filesystem::path& scene_path, Overwrite overwrite);
Animation read_gif(const std::filesystem::path& path);

struct Comparison {
  double mean_error = 0, rms_error = 0, psnr = 0, max_error = 0;  // per channel value, 0..1
  int max_x = 0, max_y = 0, max_c = 0;
  std::uint64_t n_warn = 0, n_fail = 0;  // pixels over the warn / fail threshold
};
// ImageBufAlgo::compare. Throws Error if the sizes differ (OIIO itself does not check them).
Comparison compare(const pixels::Rgba8Image& a, const pixels::Rgba8Image& b, float failthresh, float warnthresh);

// A picture of where two same-sized images differ: the expected image dimmed to grey, pixels whose largest
// channel difference exceeds `failthresh` in red, those over `warnthresh` in yellow.
pixels::Rgba8Image difference_picture(const pixels::Rgba8Image& expected, const pixels::Rgba8Image& actual,
                                      float failthresh, float warnthresh);

// Where the plugin is looked for, in order (for messages and tests).
std::vector<std::filesystem::path> plugin_candidates();

}  // namespace image
