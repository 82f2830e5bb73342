/* img_test.c — checks img.h through the module prt-oiio.so: round trips, rounding, temp+rename, compare, load errors. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <sys/wait.h>
#include <unistd.h>
#include "render/img.h"

static int fails, checks;
#define CHECK(c) do { checks++; if (!(c)) { fails++; fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #c); } } while (0)

static int count_entries(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    if (!d)
        return -1;
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            n++;
    closedir(d);
    return n;
}

/* In a child process (the module is loaded once per process): with PRT_OIIO_MODULE naming a
 * missing file every call fails with the loader's reason; returns 1 when it does. */
static int missing_module_fails(const char *dir)
{
    pid_t pid = fork();
    if (pid < 0)
        return 0;
    if (pid == 0) {
        char mod[512], want[1024], err[1024] = "", path[600];
        snprintf(mod, sizeof mod, "%s/missing/prt-oiio.so", dir);
        snprintf(want, sizeof want, "cannot load the image module prt-oiio.so: %s: cannot open "
                 "shared object file: No such file or directory", mod);
        setenv("PRT_OIIO_MODULE", mod, 1);
        img_preload();
        img_preload_wait();
        float px[3] = {1, 0, 0};
        ImgBuf one = {1, 1, 3, px}, r;
        ImgDiff d;
        snprintf(path, sizeof path, "%s/m.png", dir);
        int ok = img_write(path, &one, err, sizeof err) == -1 && !strcmp(err, want);
        if (!ok)
            fprintf(stderr, "write: got '%s'\nwant '%s'\n", err, want);
        err[0] = '\0';
        ok = ok && img_read(path, &r, err, sizeof err) == -1 && !strcmp(err, want) && !r.pix;
        err[0] = '\0';
        ok = ok && img_compare(&one, &one, 0.04, &d, NULL, err, sizeof err) == -1 &&
             !strcmp(err, want);
        ok = ok && access(path, F_OK) != 0;
        _exit(ok ? 0 : 1);
    }
    int st;
    if (waitpid(pid, &st, 0) != pid)
        return 0;
    return WIFEXITED(st) && WEXITSTATUS(st) == 0;
}

int main(void)
{
    char dir[] = "/tmp/prt-img-test-XXXXXX";
    char path[512], err[256];
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    CHECK(missing_module_fails(dir));
    /* the module (prt-oiio.so in the build tree, two levels above this program) loads on a
     * thread while the test goes on; a second preload is harmless */
    img_preload();
    img_preload();
    enum { W = 7, H = 5 };
    float pix[W * H * 4];
    for (int i = 0; i < W * H; i++) {
        pix[i * 4 + 0] = (float)i / (W * H - 1);
        pix[i * 4 + 1] = 0.5f / 255.0f + 0.001f;  /* rounds up to 1 */
        pix[i * 4 + 2] = 1.4f / 255.0f;           /* rounds down to 1 */
        pix[i * 4 + 3] = (i % 2) ? 1.0f : 0.0f;
    }
    pix[0] = -1.0f;
    pix[4] = 2.0f;
    ImgBuf img = {W, H, 4, pix};

    /* PNG RGBA round trip, 8 bits with round to nearest */
    snprintf(path, sizeof path, "%s/a.png", dir);
    CHECK(img_write(path, &img, err, sizeof err) == 0);
    ImgBuf r;
    CHECK(img_read(path, &r, err, sizeof err) == 0);
    CHECK(r.width == W && r.height == H && r.channels == 4);
    if (r.pix) {
        CHECK(r.pix[0] == 0.0f);
        CHECK(r.pix[4] == 1.0f);
        CHECK(fabsf(r.pix[1] * 255.0f - 1.0f) < 1e-4f);
        CHECK(fabsf(r.pix[2] * 255.0f - 1.0f) < 1e-4f);
        CHECK(r.pix[3] == 0.0f && r.pix[7] == 1.0f);
        for (int i = 2; i < W * H; i++)
            CHECK(fabsf(r.pix[i * 4] * 255.0f - floorf(pix[i * 4] * 255.0f + 0.5f)) < 1e-3f);
    }
    img_free(&r);
    CHECK(r.pix == NULL);

    /* every format by extension; alpha dropped where the format has none */
    const char *exts[] = {"tga", "ppm", "exr", "tif", "bmp", "jpg", "hdr"};
    for (size_t k = 0; k < sizeof exts / sizeof *exts; k++) {
        snprintf(path, sizeof path, "%s/b.%s", dir, exts[k]);
        int rc = img_write(path, &img, err, sizeof err);
        if (rc != 0)
            fprintf(stderr, "%s: %s\n", exts[k], err);
        CHECK(rc == 0);
        ImgBuf q;
        CHECK(img_read(path, &q, err, sizeof err) == 0);
        CHECK(q.width == W && q.height == H && (q.channels == 3 || q.channels == 4));
        if (!strcmp(exts[k], "ppm") || !strcmp(exts[k], "jpg") || !strcmp(exts[k], "hdr"))
            CHECK(q.channels == 3);
        if (!strcmp(exts[k], "exr"))
            CHECK(q.pix && fabsf(q.pix[8] - pix[8]) < 1e-3f); /* half floats, no quantising */
        img_free(&q);
    }

    /* a failed write leaves nothing behind */
    int before = count_entries(dir);
    snprintf(path, sizeof path, "%s/c.unknownext", dir);
    CHECK(img_write(path, &img, err, sizeof err) == -1);
    CHECK(strncmp(err, "cannot write '", 14) == 0);
    snprintf(path, sizeof path, "%s/nodir/c.png", dir);
    CHECK(img_write(path, &img, err, sizeof err) == -1);
    CHECK(strstr(err, "No such file or directory") != NULL);
    CHECK(count_entries(dir) == before);

    /* read errors */
    snprintf(path, sizeof path, "%s/missing.png", dir);
    CHECK(img_read(path, &r, err, sizeof err) == -1);
    snprintf(path, sizeof path, "cannot read '%s/missing.png': No such file or directory", dir);
    CHECK(strcmp(err, path) == 0);
    if (strcmp(err, path))
        fprintf(stderr, "got: %s\n", err);

    /* compare */
    ImgBuf a = {W, H, 4, pix}, b;
    float pix2[W * H * 3];
    for (int i = 0; i < W * H; i++)
        for (int c = 0; c < 3; c++)
            pix2[i * 3 + c] = pix[i * 4 + c];
    b = (ImgBuf){W, H, 3, pix2};
    ImgDiff d;
    CHECK(img_compare(&a, &b, 0.04, &d, NULL, err, sizeof err) == 0);
    CHECK(isinf(d.psnr) && d.rms == 0 && d.max_err == 0 && d.pixels_off == 0 && d.frac_off == 0);
    pix2[3 * 3 + 1] += 0.5f;   /* one channel of pixel 3 off by 0.5 */
    pix2[5 * 3 + 0] += 0.03f;  /* under the threshold */
    pix2[5 * 3 + 2] += 0.02f;
    pix2[6 * 3 + 0] += 0.05f;  /* two channels of pixel 6 over it */
    pix2[6 * 3 + 1] += 0.05f;
    CHECK(img_compare(&a, &b, 0.04, &d, NULL, err, sizeof err) == 0);
    double se = 0.25 + 0.0009 + 0.0004 + 0.0025 + 0.0025;
    double rms = sqrt(se / (W * H * 3));
    CHECK(fabs(d.rms - rms) < 1e-6);
    CHECK(fabs(d.psnr - 20 * log10(1 / rms)) < 1e-4);
    CHECK(fabs(d.max_err - 0.5) < 1e-6);
    CHECK(d.pixels_off == 2);
    CHECK(fabs(d.frac_off - 2.0 / (W * H)) < 1e-12);
    fprintf(stderr, "psnr %.4f rms %.6f max %.4f off %ld\n", d.psnr, d.rms, d.max_err, d.pixels_off);

    snprintf(path, sizeof path, "%s/heat.png", dir);
    CHECK(img_compare(&a, &b, 0.04, &d, path, err, sizeof err) == 0);
    CHECK(img_read(path, &r, err, sizeof err) == 0);
    CHECK(r.width == W && r.height == H && r.channels == 3);
    if (r.pix) {
        CHECK(r.pix[0] == 0 && r.pix[1] == 0 && r.pix[2] == 0);   /* same: black */
        CHECK(r.pix[3 * 3 + 0] > 0.9f);                           /* 0.5 off: hot */
        CHECK(r.pix[6 * 3 + 0] > 0.0f);
    }
    img_free(&r);

    ImgBuf small = {W - 1, H, 3, pix2};
    CHECK(img_compare(&a, &small, 0.04, &d, NULL, err, sizeof err) == -1);
    CHECK(strcmp(err, "cannot compare: images differ in size (7x5 and 6x5)") == 0);

    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    printf("%d passed, %d failed\n", checks - fails, fails);
    return fails ? 1 : 0;
}
