// build/orientlab-image.so: PNG read/write and image comparison through OpenImageIO (see plugin_api.h for why
// this is a separate, dlopened module). Only plain C crosses the boundary; no exception escapes it.
#include "image/plugin_api.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

constexpr const char* kSceneAttribute = "orientlab:scene";

void set_error(char* err, size_t errlen, const std::string& message) {
  if (err == nullptr || errlen == 0) return;
  std::snprintf(err, errlen, "%s", message.c_str());
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

bool encode(int w, int h, const unsigned char* rgba, const char* scene_json, std::vector<unsigned char>& png,
            std::string& error) {
  auto out = OIIO::ImageOutput::create("png");
  if (!out) {
    error = "OpenImageIO has no PNG writer: " + trimmed(OIIO::geterror());
    return false;
  }
  OIIO::Filesystem::IOVecOutput memory(png);
  if (!out->set_ioproxy(&memory)) {
    error = "OpenImageIO's PNG writer cannot write to memory";
    return false;
  }
  OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
  if (scene_json != nullptr) spec.attribute(kSceneAttribute, scene_json);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // our pixels are straight alpha: store them as they are
  if (!out->open("memory.png", spec)) {
    error = trimmed(out->geterror());
    return false;
  }
  const bool wrote = out->write_image(OIIO::TypeDesc::UINT8, rgba);
  const std::string write_error = wrote ? std::string() : trimmed(out->geterror());
  const bool closed = out->close();
  if (!wrote || !closed) {
    error = wrote ? trimmed(out->geterror()) : write_error;
    if (error.empty()) error = "encoding failed";
    return false;
  }
  return true;
}

// libpng reports a truncated file through a longjmp that skips OIIO's destructors (a leak ASan sees, OIIO 2.4),
// so a PNG's chunk structure is walked here first: signature, then length/type/data/CRC chunks up to IEND, all
// inside the bytes. Returns "" if sound, else the problem.
std::string png_structure_problem(const unsigned char* bytes, size_t size) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size < 8 || std::memcmp(bytes, kSignature, 8) != 0) return "not a PNG file (no PNG signature)";
  for (size_t at = 8;;) {
    if (size - at < 8) return "truncated PNG (no IEND chunk before the end of the file)";
    const unsigned char* chunk = bytes + at;
    const size_t length = size_t(chunk[0]) << 24 | size_t(chunk[1]) << 16 | size_t(chunk[2]) << 8 | chunk[3];
    if (length > 0x7fffffffUL || size - at - 8 < length + 4)
      return "truncated PNG (chunk " + std::string(reinterpret_cast<const char*>(chunk + 4), 4) + " at byte " +
             std::to_string(at) + " runs past the end of the file)";
    if (std::memcmp(chunk + 4, "IEND", 4) == 0) return "";
    at += 12 + length;
  }
}

// Grey, grey+alpha, RGB or RGBA (nc channels) → RGBA, malloc'ed (NULL if memory ran out).
unsigned char* expanded_to_rgba(const std::vector<unsigned char>& src, size_t npix, int nc) {
  auto* out = static_cast<unsigned char*>(std::malloc(npix * 4));
  if (out == nullptr) return nullptr;
  for (size_t i = 0; i < npix; ++i) {
    const unsigned char* s = &src[i * size_t(nc)];
    unsigned char* d = &out[i * 4];
    if (nc <= 2) d[0] = d[1] = d[2] = s[0];
    else d[0] = s[0], d[1] = s[1], d[2] = s[2];
    d[3] = nc == 4 ? s[3] : nc == 2 ? s[1] : 255;
  }
  return out;
}

// An animated GIF through OpenImageIO's GIF writer: one subimage per frame and FramesPerSecond (GIF keeps a delay
// in 1/100 s, so the rate read back is 100 / floor(100 / fps)). The writer (OIIO 2.4) always loops forever.
bool write_gif_to(const std::string& file, int w, int h, int n, const unsigned char* rgba, int fps,
                  std::string& error) {
  auto out = OIIO::ImageOutput::create("gif");  // by format name: the scratch file has no .gif extension
  if (!out) {
    error = "OpenImageIO has no GIF writer: " + trimmed(OIIO::geterror());
    return false;
  }
  OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
  const int rate[2] = {fps, 1};
  spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
  spec.attribute("oiio:Movie", 1);
  std::vector<OIIO::ImageSpec> specs(size_t(n), spec);
  const size_t frame_bytes = size_t(w) * size_t(h) * 4;
  bool ok = out->open(file, n, specs.data());
  for (int i = 0; ok && i < n; ++i) {
    if (i > 0) ok = out->open(file, spec, OIIO::ImageOutput::AppendSubimage);
    if (ok) ok = out->write_image(OIIO::TypeDesc::UINT8, rgba + frame_bytes * size_t(i));
  }
  const std::string write_error = ok ? std::string() : trimmed(out->geterror());
  const bool closed = out->close();
  if (!ok || !closed) {
    error = !ok ? write_error : trimmed(out->geterror());
    if (error.empty()) error = "encoding failed";
    return false;
  }
  return true;
}

}  // namespace

extern "C" {

int orientlab_image_abi(void) { return ORIENTLAB_IMAGE_ABI; }

int orientlab_image_encode_png(int w, int h, const unsigned char* rgba, const char* scene_json, unsigned char** png,
                               size_t* size, char* err, size_t errlen) {
  try {
    *png = nullptr;
    *size = 0;
    if (w <= 0 || h <= 0 || rgba == nullptr) {
      set_error(err, errlen, "nothing to write (empty image)");
      return 0;
    }
    std::vector<unsigned char> bytes;
    std::string error;
    if (!encode(w, h, rgba, scene_json, bytes, error)) {
      set_error(err, errlen, "cannot encode PNG: " + error);
      return 0;
    }
    *png = static_cast<unsigned char*>(std::malloc(bytes.size()));
    if (*png == nullptr) {
      set_error(err, errlen, "out of memory");
      return 0;
    }
    std::memcpy(*png, bytes.data(), bytes.size());
    *size = bytes.size();
    return 1;
  } catch (const std::exception& e) {
    set_error(err, errlen, std::string("cannot encode PNG: ") + e.what());
    return 0;
  }
}

int orientlab_image_decode_png(const unsigned char* bytes, size_t size, const char* name, int* w, int* h,
                               unsigned char** rgba, char** scene_json, char* err, size_t errlen) {
  try {
    const std::string path = name;  // (for messages: the bytes were read by the caller)
    *rgba = nullptr;
    *scene_json = nullptr;
    if (const std::string problem = png_structure_problem(bytes, size); !problem.empty()) {
      set_error(err, errlen, path + ": " + problem);
      return 0;
    }
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // give back straight alpha, as written (no premultiplying)
    OIIO::Filesystem::IOMemReader memory(bytes, size);
    auto in = OIIO::ImageInput::create("png", false, &config, &memory);
    OIIO::ImageSpec opened;
    if (!in || !in->open(path, opened, config)) {
      set_error(err, errlen, path + ": cannot read image: " + trimmed(in ? in->geterror() : OIIO::geterror()));
      return 0;
    }
    const OIIO::ImageSpec& spec = in->spec();
    const int nc = spec.nchannels;
    if (spec.width <= 0 || spec.height <= 0 || nc < 1 || nc > 4) {
      set_error(err, errlen, path + ": unsupported PNG layout");
      return 0;
    }
    // The header's size is the file's claim: refuse a huge one before allocating for it (a 300-byte PNG can
    // claim 30000 x 30000 pixels).
    if (1LL * spec.width * spec.height > ORIENTLAB_IMAGE_MAX_PIXELS) {
      set_error(err, errlen, path + ": " + std::to_string(spec.width) + " x " +
                                 std::to_string(spec.height) + " pixels, over the limit of " +
                                 std::to_string(ORIENTLAB_IMAGE_MAX_PIXELS) + " pixels (width x height)");
      return 0;
    }
    const size_t npix = size_t(spec.width) * size_t(spec.height);
    std::vector<unsigned char> src(npix * size_t(nc));
    if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::UINT8, src.data())) {
      set_error(err, errlen, path + ": corrupt PNG: " + trimmed(in->geterror()));
      return 0;
    }
    unsigned char* out = expanded_to_rgba(src, npix, nc);
    if (out == nullptr) {
      set_error(err, errlen, path + ": out of memory");
      return 0;
    }
    const std::string json = spec.get_string_attribute(kSceneAttribute);
    if (spec.find_attribute(kSceneAttribute) != nullptr) *scene_json = strdup(json.c_str());
    *w = spec.width;
    *h = spec.height;
    *rgba = out;
    return 1;
  } catch (const std::exception& e) {
    set_error(err, errlen, std::string(name) + ": " + e.what());
    return 0;
  }
}

void orientlab_image_free(void* p) { std::free(p); }

int orientlab_image_compare(int w, int h, const unsigned char* a, const unsigned char* b, float failthresh,
                            float warnthresh, orientlab_compare_result* out, char* err, size_t errlen) {
  try {
    const OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
    // Wrap the caller's buffers without copying (ImageBuf never writes through these).
    const OIIO::ImageBuf A(spec, const_cast<unsigned char*>(a));
    const OIIO::ImageBuf B(spec, const_cast<unsigned char*>(b));
    const auto r = OIIO::ImageBufAlgo::compare(A, B, failthresh, warnthresh);
    // r.error is also set when any pixel fails (OIIO 2.4), so real errors are told by OIIO's error state.
    if (OIIO::has_error()) {
      set_error(err, errlen, "image comparison failed: " + trimmed(OIIO::geterror()));
      return 0;
    }
    *out = orientlab_compare_result{r.meanerror, r.rms_error, r.PSNR, r.maxerror, r.maxx, r.maxy, r.maxc,
                                    static_cast<unsigned long long>(r.nwarn),
                                    static_cast<unsigned long long>(r.nfail)};
    return 1;
  } catch (const std::exception& e) {
    set_error(err, errlen, std::string("image comparison failed: ") + e.what());
    return 0;
  }
}

int orientlab_image_encode_gif(int w, int h, int n, const unsigned char* rgba, int fps, const char* scratch, char* err,
                               size_t errlen) {
  try {
    if (w <= 0 || h <= 0 || n <= 0 || rgba == nullptr || fps <= 0) {
      set_error(err, errlen, "nothing to write (no frames)");
      return 0;
    }
    std::string error;
    if (!write_gif_to(scratch, w, h, n, rgba, fps, error)) {
      set_error(err, errlen, "cannot encode GIF: " + error);
      return 0;
    }
    return 1;
  } catch (const std::exception& e) {
    set_error(err, errlen, std::string("cannot encode GIF: ") + e.what());
    return 0;
  }
}

int orientlab_image_read_gif(const char* path, int* w, int* h, int* n, unsigned char** rgba, double* fps, int* loops,
                             char* err, size_t errlen) {
  try {
    *rgba = nullptr;
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
      set_error(err, errlen, std::string(path) + ": cannot read image: " + trimmed(OIIO::geterror()));
      return 0;
    }
    if (std::strcmp(in->format_name(), "gif") != 0) {
      set_error(err, errlen, std::string(path) + ": not a GIF file (it is " + in->format_name() + ")");
      return 0;
    }
    const OIIO::ImageSpec first = in->spec();
    if (1LL * first.width * first.height > ORIENTLAB_IMAGE_MAX_PIXELS) {
      set_error(err, errlen, std::string(path) + ": frames over the limit of " +
                                 std::to_string(ORIENTLAB_IMAGE_MAX_PIXELS) + " pixels (width x height)");
      return 0;
    }
    const size_t frame_bytes = size_t(first.width) * size_t(first.height) * 4;
    std::vector<unsigned char> all;
    int count = 0;
    for (; in->seek_subimage(count, 0); ++count) {
      const OIIO::ImageSpec& spec = in->spec();
      if (spec.width != first.width || spec.height != first.height || spec.nchannels != 4) {
        set_error(err, errlen, std::string(path) + ": frame " + std::to_string(count) + " differs in size or layout");
        return 0;
      }
      all.resize(frame_bytes * size_t(count + 1));
      if (!in->read_image(count, 0, 0, 4, OIIO::TypeDesc::UINT8, all.data() + frame_bytes * size_t(count))) {
        set_error(err, errlen, std::string(path) + ": corrupt GIF: " + trimmed(in->geterror()));
        return 0;
      }
    }
    auto* out = static_cast<unsigned char*>(std::malloc(all.empty() ? 1 : all.size()));
    if (out == nullptr) {
      set_error(err, errlen, std::string(path) + ": out of memory");
      return 0;
    }
    std::memcpy(out, all.data(), all.size());
    const int rate[2] = {0, 1};
    const OIIO::ParamValue* p = first.find_attribute("FramesPerSecond", OIIO::TypeRational);
    const int* r = p != nullptr ? static_cast<const int*>(p->data()) : rate;
    *fps = r[1] != 0 ? double(r[0]) / double(r[1]) : 0.0;
    *loops = first.get_int_attribute("oiio:LoopCount", first.get_int_attribute("gif:LoopCount", -1));
    *w = first.width;
    *h = first.height;
    *n = count;
    *rgba = out;
    return 1;
  } catch (const std::exception& e) {
    set_error(err, errlen, std::string(path) + ": " + e.what());
    return 0;
  }
}

}  // extern "C"
