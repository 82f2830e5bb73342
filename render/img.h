/* img.h — the C face of the one C++ file that wraps OpenImageIO (image read, write, compare), loaded on demand. */
#ifndef PRT_IMG_H
#define PRT_IMG_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ImgBuf {
    int width, height, channels;    /* channels 1..4 */
    float *pix;                     /* width*height*channels, top row first, malloc'd */
} ImgBuf;

/* Writes pix (floats in [0,1]) to path, format by extension (png, tga, ppm, exr, tiff, jpg,
 * hdr...), 8 bits per channel for 8-bit formats (round to nearest), through a temporary file
 * in the same directory that is renamed over path only when complete. Returns 0, or -1 with a
 * message in err. */
int img_write(const char *path, const ImgBuf *img, char *err, size_t errlen);
/* Reads any format OpenImageIO reads, as floats (no colour conversion). */
int img_read(const char *path, ImgBuf *img, char *err, size_t errlen);
void img_free(ImgBuf *img);

typedef struct ImgDiff {
    double psnr;            /* dB over the RGB channels, peak 1.0; INFINITY when identical */
    double rms;             /* RMS error over RGB, in [0,1] units */
    double max_err;         /* largest absolute channel difference */
    double frac_off;        /* fraction of pixels with any RGB channel off by more than thresh */
    long pixels_off;
} ImgDiff;

/* Compares the RGB channels of two images of the same size; thresh is 0.04 by convention.
 * When heat_path is non-NULL writes a heat map of the per-pixel difference there. */
int img_compare(const ImgBuf *a, const ImgBuf *b, double thresh, ImgDiff *out,
                const char *heat_path, char *err, size_t errlen);

/* Added by H11. The functions above are OpenImageIO's, from the module prt-oiio.so, which is
 * dlopen()ed once per process (its ~260 libraries take 0.5-2 s to load); every call above
 * waits until it is loaded, loading it if nobody has started to. When the module cannot be
 * loaded they fail with "cannot load the image module prt-oiio.so: <reason>".
 * img_preload() starts loading it on a background thread and returns at once, so that the load
 * overlaps other work; it does nothing when a load has already started. */
void img_preload(void);
/* Waits until a load that img_preload() started has ended and its thread has exited (returns
 * at once when none did). Call it before the process exits, on every path that called
 * img_preload(): exiting while the loader thread runs (the libraries' constructors, or its
 * thread-local destructors) is not safe. */
void img_preload_wait(void);

/* Added by H19: filtered texture lookups by OpenImageIO's TextureSystem, for the opt-in
 * `--texture-filter=mipmap` (docs/FILTERING.md). One TextureSystem per process, created on
 * first use, shared by all threads (every function below is thread-safe); MIP levels are made
 * on the fly from the base image (OIIO's "automip"), tiles cached (at most 256 MB).
 *
 * Coordinates are OpenImageIO's: s runs left to right, t top to bottom, one image per unit.
 * For POV-Ray's image coordinates (u to the right, v up, <0,0> the bottom-left corner):
 * s = u, t = 1 - v, and each t derivative is minus the v derivative.
 * dsdx, dtdx, dsdy, dtdy: how far s and t move across the pixel's footprint, along its two
 * axes (any two vectors spanning the footprint ellipse; see render/texfilter.h). All zero
 * gives a plain bilinear lookup of the finest level. */
typedef struct ImgTexture ImgTexture;   /* opaque; made by img_texture_new */

enum {
    IMG_WRAP_PERIODIC = 0,  /* tiled maps: the image repeats */
    IMG_WRAP_CLAMP = 1,     /* `once` maps: the edge pixels continue */
    IMG_WRAP_BLACK = 2      /* zero outside [0,1] */
};

/* Makes img (1 to 4 channels of linear-light floats, top row first: decode gamma BEFORE, so
 * that the filter averages light, not encoded values) available for filtered lookups. The
 * pixels are copied; img may be freed afterwards. Loads the image module when it is not
 * loaded yet. Returns NULL with a message in err on failure. */
ImgTexture *img_texture_new(const ImgBuf *img, char *err, size_t errlen);
/* Filtered lookup: writes nchannels floats (1..4) to out; channels beyond the image's get 0,
 * a one-channel image gives the same value in the first three. wrap is an IMG_WRAP_* value for
 * both s and t. Returns 0, or -1 (out zeroed) when tex is NULL or the lookup failed. */
int img_texture(const ImgTexture *tex, int wrap, float s, float t, float dsdx, float dtdx,
                float dsdy, float dtdy, int nchannels, float *out);
/* The same on an image file read by the TextureSystem itself (values as stored, no gamma
 * decoding: right for linear files such as exr and hdr, and for data maps). */
int img_texture_file(const char *path, int wrap, float s, float t, float dsdx, float dtdx,
                     float dsdy, float dtdy, int nchannels, float *out, char *err, size_t errlen);
/* Forgets tex (its cached tiles are dropped). NULL is allowed. */
void img_texture_free(ImgTexture *tex);

#ifdef __cplusplus
}
#endif
#endif
