// The C interface of the OpenImageIO plugin build/orientlab-image.so.
//
// Why a plugin: linking OpenImageIO costs ~0.26 s and ~127 MiB at every process start, and the one-shot
// calculator (`orientlab convert ...`) must start in a few ms. So OIIO lives only in this MODULE library,
// which src/image/loader.cpp dlopens the first time an image is read, written or compared.
// Plain C types only, so the two sides never share a C++ ABI. Every function returns 1 on success,
// 0 on failure with a message in err (always NUL-terminated, truncated to errlen).
#pragma once
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ORIENTLAB_IMAGE_ABI 4

#if defined(ORIENTLAB_IMAGE_EXPORT)
#define ORIENTLAB_IMAGE_API __attribute__((visibility("default")))
#else
#define ORIENTLAB_IMAGE_API
#endif

typedef struct orientlab_compare_result {
  double mean_error, rms_error, psnr, max_error;  // per channel value, in [0, 1]
  int max_x, max_y, max_c;                        // where the largest difference is
  unsigned long long n_warn, n_fail;              // pixels over warnthresh / failthresh
} orientlab_compare_result;

// ABI version of the plugin; the loader refuses a plugin whose version differs.
ORIENTLAB_IMAGE_API int orientlab_image_abi(void);

// Encodes w×h RGBA8 pixels (top row first) as a PNG in memory, with scene_json (may be NULL) stored in the
// string attribute "orientlab:scene". *png is malloc'ed (*size bytes); free it with orientlab_image_free. The
// caller writes the bytes (atomically, checked: sys::write_file_atomically), so no file is written here.
ORIENTLAB_IMAGE_API int orientlab_image_encode_png(int w, int h, const unsigned char* rgba, const char* scene_json,
                                                   unsigned char** png, size_t* size, char* err, size_t errlen);

// Largest image orientlab_image_decode_png decodes (width × height), checked from the header before any pixel
// memory is allocated.
#define ORIENTLAB_IMAGE_MAX_PIXELS (4096LL * 4096LL)

// Decodes a PNG's bytes (size of them, read by the caller: the plugin opens no file, so a file is opened and
// checked once, by the caller) as RGBA8 (grey and RGB are expanded, alpha 255), top row first; `name` is for
// messages only. *rgba is malloc'ed; *scene_json is a malloc'ed copy of the "orientlab:scene" attribute or
// NULL if the file has none. Free both with orientlab_image_free.
ORIENTLAB_IMAGE_API int orientlab_image_decode_png(const unsigned char* bytes, size_t size, const char* name, int* w,
                                                   int* h, unsigned char** rgba, char** scene_json, char* err,
                                                   size_t errlen);
ORIENTLAB_IMAGE_API void orientlab_image_free(void* p);

// ImageBufAlgo::compare of two w×h RGBA8 images (the caller has checked that the sizes agree).
ORIENTLAB_IMAGE_API int orientlab_image_compare(int w, int h, const unsigned char* a, const unsigned char* b, float failthresh,
                            float warnthresh, orientlab_compare_result* out, char* err, size_t errlen);

// Encodes n frames (each w×h RGBA8, top row first, back to back in rgba) as one animated GIF of fps frames per
// second, looping forever, into the file `scratch` (OpenImageIO's GIF writer writes only to a named file): the
// caller makes that file, reads it back, writes the target atomically and removes the scratch file (it is
// the caller's, so a signal removes it too).
ORIENTLAB_IMAGE_API int orientlab_image_encode_gif(int w, int h, int n, const unsigned char* rgba, int fps,
                                                   const char* scratch, char* err, size_t errlen);

// Reads a GIF: *n frames of *w×*h RGBA8 back to back in *rgba (malloc'ed; free with orientlab_image_free), its
// frame rate (0 if it has none) and loop count (-1 if it has none).
ORIENTLAB_IMAGE_API int orientlab_image_read_gif(const char* path, int* w, int* h, int* n, unsigned char** rgba, double* fps,
                             int* loops, char* err, size_t errlen);

#ifdef __cplusplus
}
#endif
