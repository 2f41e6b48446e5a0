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

#define ORIENTLAB_IMAGE_ABI 2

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

// Writes w×h RGBA8 pixels (top row first) as a PNG with scene_json (may be NULL) stored in the string
// attribute "orientlab:scene". Atomic: a temporary file in the same directory, then renamed into place.
// With overwrite == 0 an existing file is an error (checked atomically: link(2), not test-then-rename).
ORIENTLAB_IMAGE_API int orientlab_image_write_png(const char* path, int w, int h, const unsigned char* rgba, const char* scene_json,
                              int overwrite, char* err, size_t errlen);

// Reads a PNG as RGBA8 (grey and RGB are expanded, alpha 255), top row first. *rgba is malloc'ed; *scene_json
// is a malloc'ed copy of the "orientlab:scene" attribute or NULL if the file has none. Free both with
// orientlab_image_free.
ORIENTLAB_IMAGE_API int orientlab_image_read_png(const char* path, int* w, int* h, unsigned char** rgba, char** scene_json, char* err,
                             size_t errlen);
ORIENTLAB_IMAGE_API void orientlab_image_free(void* p);

// ImageBufAlgo::compare of two w×h RGBA8 images (the caller has checked that the sizes agree).
ORIENTLAB_IMAGE_API int orientlab_image_compare(int w, int h, const unsigned char* a, const unsigned char* b, float failthresh,
                            float warnthresh, orientlab_compare_result* out, char* err, size_t errlen);

// Writes n frames (each w×h RGBA8, top row first, back to back in rgba) as one animated GIF of fps frames per
// second, looping forever. With scene_json and scene_path, the scene is written to scene_path too (a GIF has
// no room for it). Atomic and overwrite as for write_png, for both files.
ORIENTLAB_IMAGE_API int orientlab_image_write_gif(const char* path, int w, int h, int n, const unsigned char* rgba, int fps,
                              const char* scene_json, const char* scene_path, int overwrite, char* err,
                              size_t errlen);

// Reads a GIF: *n frames of *w×*h RGBA8 back to back in *rgba (malloc'ed; free with orientlab_image_free), its
// frame rate (0 if it has none) and loop count (-1 if it has none).
ORIENTLAB_IMAGE_API int orientlab_image_read_gif(const char* path, int* w, int* h, int* n, unsigned char** rgba, double* fps,
                             int* loops, char* err, size_t errlen);

#ifdef __cplusplus
}
#endif
