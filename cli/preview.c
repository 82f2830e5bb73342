/* preview.c — the REPL's terminal preview: a 24-bit ANSI half-block rendering sized to the terminal. */
#include "cli/repl.h"

#include <sys/ioctl.h>
#include <unistd.h>

void cli_term_size(int fd, int *cols, int *rows)
{
    struct winsize ws;
    *cols = 80;
    *rows = 24;
    if (ioctl(fd, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 && ws.ws_row > 0) {
        *cols = ws.ws_col;
        *rows = ws.ws_row;
    }
}

static int to8(double v)
{
    if (!(v > 0)) return 0;
    if (v >= 1) return 255;
    return (int)(v * 255.0 + 0.5);
}

/* Box-filtered average of the source pixels covering target pixel (tx, ty). */
static void sample(const float *px, int w, int h, int tw, int th, int tx, int ty, int rgb[3])
{
    int x0 = (int)((long)tx * w / tw), x1 = (int)((long)(tx + 1) * w / tw);
    int y0 = (int)((long)ty * h / th), y1 = (int)((long)(ty + 1) * h / th);
    if (x1 <= x0) x1 = x0 + 1;
    if (y1 <= y0) y1 = y0 + 1;
    if (x1 > w) x1 = w;
    if (y1 > h) y1 = h;
    double s[3] = {0, 0, 0};
    int n = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++, n++)
            for (int c = 0; c < 3; c++) s[c] += px[((size_t)y * (size_t)w + (size_t)x) * 4 + (size_t)c];
    for (int c = 0; c < 3; c++) rgb[c] = to8(n ? s[c] / n : 0);
}

void cli_preview(FILE *out, const float *rgba, int w, int h, int cols, int rows)
{
    if (w <= 0 || h <= 0 || cols <= 0 || rows <= 0) return;
    int maxw = cols, maxh = rows * 2;
    /* fit, never enlarging; a cell is about twice as tall as wide, a half block is square */
    double s = 1.0;
    if ((double)maxw / w < s) s = (double)maxw / w;
    if ((double)maxh / h < s) s = (double)maxh / h;
    int tw = (int)(w * s), th = (int)(h * s);
    if (tw < 1) tw = 1;
    if (th < 2) th = 2;
    th &= ~1;
    for (int ty = 0; ty < th; ty += 2) {
        int prev_t[3] = {-1, -1, -1}, prev_b[3] = {-1, -1, -1};
        for (int tx = 0; tx < tw; tx++) {
            int t[3], b[3];
            sample(rgba, w, h, tw, th, tx, ty, t);
            sample(rgba, w, h, tw, th, tx, ty + 1, b);
            if (t[0] != prev_t[0] || t[1] != prev_t[1] || t[2] != prev_t[2])
                fprintf(out, "\x1b[38;2;%d;%d;%dm", t[0], t[1], t[2]);
            if (b[0] != prev_b[0] || b[1] != prev_b[1] || b[2] != prev_b[2])
                fprintf(out, "\x1b[48;2;%d;%d;%dm", b[0], b[1], b[2]);
            fputs("\xe2\x96\x80", out);   /* U+2580 upper half block */
            for (int c = 0; c < 3; c++) { prev_t[c] = t[c]; prev_b[c] = b[c]; }
        }
        fputs("\x1b[0m\n", out);
    }
    fflush(out);
}
