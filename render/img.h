/* img.h — the C face of the one C++ file that wraps OpenImageIO: image read, write, compare. */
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

#ifdef __cplusplus
}
#endif
#endif
