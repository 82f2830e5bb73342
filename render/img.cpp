// img.cpp — the one C++ file: image files. Native PNG/TGA/PPM, OpenImageIO (loaded on demand) for the rest.
//
// Built twice from this one file:
//  - into libprt.a (default): img.h's functions. PNG, TGA and PPM are written, and PNG is read,
//    here with zlib; every other format goes through the OpenImageIO module below, which is
//    dlopen()ed the first time it is needed. prt itself does not link OpenImageIO: Debian's
//    libOpenImageIO pulls in ~260 shared libraries, whose loading alone costs 0.5-2 s on every
//    start, while a whole small render takes milliseconds.
//  - with -DPRT_IMG_MODULE into prt-oiio.so: the OpenImageIO wrapper (write, read), C entry
//    points only, every exception caught at the boundary.
// Writes always go to a temporary in the same directory, renamed over the target when complete.

#include "render/img.h"

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <fcntl.h>
#include <pthread.h>
#include <unistd.h>

namespace {

void set_err(char *err, size_t errlen, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

void set_err(char *err, size_t errlen, const char *fmt, ...)
{
    if (!err || errlen == 0)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

std::string lower_ext(const char *path)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    const char *dot = strrchr(base, '.');
    std::string e = dot ? dot + 1 : "";
    for (auto &c : e)
        c = (char)tolower((unsigned char)c);
    return e;
}

} // namespace

#ifdef PRT_IMG_MODULE
/* ======================================================================================== */
/* prt-oiio.so: the OpenImageIO wrapper                                                     */
/* ======================================================================================== */

#include <OpenImageIO/imageio.h>
#include <memory>

using namespace OIIO;

namespace {

// OIIO messages may end with a newline or hold several lines; keep the first line only.
std::string first_line(std::string s)
{
    size_t nl = s.find('\n');
    if (nl != std::string::npos)
        s.erase(nl);
    while (!s.empty() && (s.back() == '\r' || s.back() == ' '))
        s.pop_back();
    return s;
}

bool is_float_format(const std::string &ext)
{
    return ext == "exr" || ext == "hdr" || ext == "rgbe" || ext == "pfm";
}

unsigned char quantise8(float v)
{
    if (!(v > 0.0f))
        return 0;
    if (v >= 1.0f)
        return 255;
    return (unsigned char)(v * 255.0f + 0.5f);
}

// Writes img to tmp in the format that path's extension names.
int oiio_write(const char *path, const char *tmp, const ImgBuf *img, char *err, size_t errlen)
{
    std::unique_ptr<ImageOutput> out = ImageOutput::create(path);
    if (!out) {
        std::string e = first_line(OIIO::geterror());
        set_err(err, errlen, "cannot write '%s': %s", path,
                e.empty() ? "unknown image format" : e.c_str());
        return -1;
    }
    const std::string ext = lower_ext(path);
    const bool fl = is_float_format(ext);
    int nch = img->channels;
    if ((nch == 4 || nch == 2) && !out->supports("alpha"))
        nch -= 1;   // the format has no alpha channel: drop it
    const size_t w = (size_t)img->width, h = (size_t)img->height;
    ImageSpec spec(img->width, img->height, nch,
                   fl ? (ext == "exr" ? TypeDesc::HALF : TypeDesc::FLOAT) : TypeDesc::UINT8);
    if (nch == 4 || nch == 2)
        spec.alpha_channel = nch - 1;
    spec.attribute("Software", "prt");
    spec.attribute("oiio:UnassociatedAlpha", 1);  // values are written as given (straight alpha)
    if (!fl)
        spec.attribute("oiio:ColorSpace", "sRGB");
    if (ext == "jpg" || ext == "jpeg")
        spec.attribute("Compression", "jpeg:95");
    std::vector<float> fpix;
    std::vector<unsigned char> bpix;
    if (fl)
        fpix.resize(w * h * (size_t)nch);
    else
        bpix.resize(w * h * (size_t)nch);
    for (size_t i = 0; i < w * h; i++) {
        const float *s = img->pix + i * (size_t)img->channels;
        for (int c = 0; c < nch; c++) {
            if (fl)
                fpix[i * (size_t)nch + (size_t)c] = std::isfinite(s[c]) ? s[c] : 0.0f;
            else
                bpix[i * (size_t)nch + (size_t)c] = quantise8(s[c]);
        }
    }
    bool ok = out->open(tmp, spec);
    if (ok)
        ok = out->write_image(fl ? TypeDesc::FLOAT : TypeDesc::UINT8,
                              fl ? (const void *)fpix.data() : (const void *)bpix.data());
    if (ok)
        ok = out->close();
    if (!ok) {
        std::string e = first_line(out->geterror());
        set_err(err, errlen, "cannot write '%s': %s", path, e.empty() ? "write failed" : e.c_str());
        return -1;
    }
    return 0;
}

int oiio_read(const char *path, ImgBuf *img, char *err, size_t errlen)
{
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);   // raw values: no premultiplication
    auto in = ImageInput::open(path, &config);
    if (!in) {
        std::string e = first_line(OIIO::geterror());
        set_err(err, errlen, "cannot read '%s': %s", path, e.empty() ? "unreadable image" : e.c_str());
        return -1;
    }
    const ImageSpec &spec = in->spec();
    int nch = spec.nchannels < 4 ? spec.nchannels : 4;
    if (spec.width <= 0 || spec.height <= 0 || nch < 1) {
        set_err(err, errlen, "cannot read '%s': empty image", path);
        return -1;
    }
    size_t n = (size_t)spec.width * (size_t)spec.height * (size_t)nch;
    float *pix = (float *)malloc(n * sizeof(float));
    if (!pix) {
        set_err(err, errlen, "cannot read '%s': out of memory", path);
        return -1;
    }
    if (!in->read_image(0, 0, 0, nch, TypeDesc::FLOAT, pix)) {
        std::string e = first_line(in->geterror());
        free(pix);
        set_err(err, errlen, "cannot read '%s': %s", path, e.empty() ? "read failed" : e.c_str());
        return -1;
    }
    in->close();
    img->width = spec.width;
    img->height = spec.height;
    img->channels = nch;
    img->pix = pix;
    return 0;
}

} // namespace

extern "C" __attribute__((visibility("default"))) int prt_oiio_write(const char *path,
                                                                     const char *tmp,
                                                                     const ImgBuf *img, char *err,
                                                                     size_t errlen)
{
    try {
        return oiio_write(path, tmp, img, err, errlen);
    } catch (const std::exception &e) {
        set_err(err, errlen, "cannot write '%s': %s", path, e.what());
    } catch (...) {
        set_err(err, errlen, "cannot write '%s': unexpected error", path);
    }
    return -1;
}

extern "C" __attribute__((visibility("default"))) int prt_oiio_read(const char *path, ImgBuf *img,
                                                                    char *err, size_t errlen)
{
    try {
        return oiio_read(path, img, err, errlen);
    } catch (const std::exception &e) {
        set_err(err, errlen, "cannot read '%s': %s", path, e.what());
    } catch (...) {
        set_err(err, errlen, "cannot read '%s': unexpected error", path);
    }
    return -1;
}

#else
/* ======================================================================================== */
/* libprt.a: img.h                                                                          */
/* ======================================================================================== */

#include <dlfcn.h>
#include <zlib.h>

#ifndef PRT_PKGLIBDIR
#define PRT_PKGLIBDIR "/usr/local/lib/prt"
#endif

namespace {

typedef int (*OiioWriteFn)(const char *, const char *, const ImgBuf *, char *, size_t);
typedef int (*OiioReadFn)(const char *, ImgBuf *, char *, size_t);

struct OiioModule {
    OiioWriteFn write;
    OiioReadFn read;
    char error[512];
};

OiioModule g_module;                          // filled once, under g_module_once
pthread_once_t g_module_once = PTHREAD_ONCE_INIT;

void load_module()
{
    std::vector<std::string> cands;
    const char *env = getenv("PRT_OIIO_MODULE");
    if (env && *env)
        cands.push_back(env);
    char self[4096];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) {
        self[n] = '\0';
        std::string dir(self);
        for (int up = 0; up < 3; up++) {   // beside the program, or up to two levels above it
            size_t s = dir.rfind('/');
            if (s == std::string::npos)
                break;
            dir.erase(s);
            cands.push_back(dir + "/prt-oiio.so");
        }
    }
    cands.push_back(std::string(PRT_PKGLIBDIR) + "/prt-oiio.so");
    std::string why;
    for (const std::string &c : cands) {
        if (access(c.c_str(), R_OK) != 0)
            continue;
        void *h = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!h) {
            const char *e = dlerror();
            why = e ? e : c;
            continue;
        }
        g_module.write = (OiioWriteFn)dlsym(h, "prt_oiio_write");
        g_module.read = (OiioReadFn)dlsym(h, "prt_oiio_read");
        if (g_module.write && g_module.read)
            return;
        why = c + ": not a prt OpenImageIO module";
        g_module.write = nullptr;
        g_module.read = nullptr;
    }
    snprintf(g_module.error, sizeof g_module.error, "%s",
             why.empty() ? "the OpenImageIO module prt-oiio.so was not found" : why.c_str());
}

const OiioModule *module()
{
    pthread_once(&g_module_once, load_module);
    return &g_module;
}

unsigned char quantise8(float v)
{
    if (!(v > 0.0f))        // also NaN
        return 0;
    if (v >= 1.0f)
        return 255;
    return (unsigned char)(v * 255.0f + 0.5f);
}

// Blocks the signals that end a process while the temporary is written and renamed, so an
// interrupt cannot leave it behind; a pending signal is delivered when the mask is restored.
struct SignalGuard {
    sigset_t old;
    SignalGuard()
    {
        sigset_t s;
        sigemptyset(&s);
        sigaddset(&s, SIGINT);
        sigaddset(&s, SIGTERM);
        sigaddset(&s, SIGHUP);
        sigaddset(&s, SIGQUIT);
        pthread_sigmask(SIG_BLOCK, &s, &old);
    }
    ~SignalGuard() { pthread_sigmask(SIG_SETMASK, &old, nullptr); }
};

// Makes a temporary file beside path, DIR/.NAME.prt-PID-N.EXT (the extension kept so that any
// writer that looks at the name sees the right one), created exclusively with the umask's mode.
std::string make_temp(const char *path, int *fd)
{
    const char *slash = strrchr(path, '/');
    std::string dir = slash ? std::string(path, (size_t)(slash - path + 1)) : std::string();
    std::string base = slash ? slash + 1 : path;
    std::string ext;
    size_t dot = base.rfind('.');
    if (dot != std::string::npos && dot > 0) {
        ext = base.substr(dot);
        base.erase(dot);
    }
    for (unsigned n = 0; n < 1000; n++) {
        char mid[64];
        snprintf(mid, sizeof mid, ".prt-%ld-%u", (long)getpid(), n);
        std::string t = dir + "." + base + mid + ext;
        *fd = open(t.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (*fd >= 0)
            return t;
        if (errno != EEXIST)
            return std::string();
    }
    errno = EEXIST;
    return std::string();
}

// ---- native writers (8 bits per channel) ---------------------------------------------------

struct Out {
    FILE *f;
    bool ok;
    void put(const void *p, size_t n)
    {
        if (ok && fwrite(p, 1, n, f) != n)
            ok = false;
    }
};

void be32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

void png_chunk(Out &o, const char *type, const unsigned char *data, size_t n)
{
    unsigned char hdr[8];
    be32(hdr, (uint32_t)n);
    memcpy(hdr + 4, type, 4);
    uLong crc = crc32(0L, (const Bytef *)type, 4);
    if (n)
        crc = crc32(crc, data, (uInt)n);
    unsigned char tail[4];
    be32(tail, (uint32_t)crc);
    o.put(hdr, 8);
    if (n)
        o.put(data, n);
    o.put(tail, 4);
}

// PNG, 8 bits, grey / grey+alpha / RGB / RGBA as the channels say; filters chosen per row
// (the smallest sum of absolute values, as libpng's heuristic does).
bool write_png(FILE *f, const std::vector<unsigned char> &px, int w, int h, int nch,
               std::string &why)
{
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    static const unsigned char ctype[5] = {0, 0, 4, 2, 6};
    const size_t stride = (size_t)w * (size_t)nch;
    std::vector<unsigned char> raw(((size_t)stride + 1) * (size_t)h);
    std::vector<unsigned char> cand[5];
    for (auto &c : cand)
        c.resize(stride);
    for (int y = 0; y < h; y++) {
        const unsigned char *cur = &px[(size_t)y * stride];
        const unsigned char *up = y ? &px[(size_t)(y - 1) * stride] : nullptr;
        unsigned long best_sum = ~0ul;
        int best = 0;
        for (int ft = 0; ft < 5; ft++) {
            unsigned long sum = 0;
            for (size_t i = 0; i < stride; i++) {
                int a = i >= (size_t)nch ? cur[i - (size_t)nch] : 0;
                int b = up ? up[i] : 0;
                int c = (up && i >= (size_t)nch) ? up[i - (size_t)nch] : 0;
                int pred = 0;
                switch (ft) {
                case 1: pred = a; break;
                case 2: pred = b; break;
                case 3: pred = (a + b) / 2; break;
                case 4: {
                    int p = a + b - c, pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
                    pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
                    break;
                }
                default: break;
                }
                unsigned char v = (unsigned char)(cur[i] - pred);
                cand[ft][i] = v;
                sum += v < 128 ? v : 256 - v;
            }
            if (sum < best_sum) {
                best_sum = sum;
                best = ft;
            }
        }
        unsigned char *row = &raw[(size_t)y * (stride + 1)];
        row[0] = (unsigned char)best;
        memcpy(row + 1, cand[best].data(), stride);
    }
    uLongf zlen = compressBound((uLong)raw.size());
    std::vector<unsigned char> z(zlen);
    if (compress2(z.data(), &zlen, raw.data(), (uLong)raw.size(), 6) != Z_OK) {
        why = "compression failed";
        return false;
    }
    Out o{f, true};
    o.put(sig, 8);
    unsigned char ihdr[13];
    be32(ihdr, (uint32_t)w);
    be32(ihdr + 4, (uint32_t)h);
    ihdr[8] = 8;
    ihdr[9] = ctype[nch];
    ihdr[10] = ihdr[11] = ihdr[12] = 0;
    png_chunk(o, "IHDR", ihdr, 13);
    unsigned char gama[4];
    be32(gama, 45455);              // 1/2.2, beside sRGB for readers that know only gAMA
    png_chunk(o, "gAMA", gama, 4);
    const unsigned char srgb = 0;   // perceptual
    png_chunk(o, "sRGB", &srgb, 1);
    static const char text[] = "Software\0prt";
    png_chunk(o, "tEXt", (const unsigned char *)text, sizeof text - 1);
    png_chunk(o, "IDAT", z.data(), zlen);
    png_chunk(o, "IEND", nullptr, 0);
    if (!o.ok)
        why = strerror(errno);
    return o.ok;
}

// Uncompressed true-colour Targa, top row first, 24 or 32 bits (grey is expanded).
bool write_tga(FILE *f, const std::vector<unsigned char> &px, int w, int h, int nch,
               std::string &why)
{
    const bool alpha = nch == 2 || nch == 4;
    unsigned char hdr[18] = {0};
    hdr[2] = 2;
    hdr[12] = (unsigned char)(w & 255);
    hdr[13] = (unsigned char)(w >> 8);
    hdr[14] = (unsigned char)(h & 255);
    hdr[15] = (unsigned char)(h >> 8);
    hdr[16] = alpha ? 32 : 24;
    hdr[17] = (unsigned char)(0x20 | (alpha ? 8 : 0));   // top-left origin, alpha bits
    Out o{f, true};
    o.put(hdr, 18);
    std::vector<unsigned char> row((size_t)w * (alpha ? 4 : 3));
    for (int y = 0; y < h && o.ok; y++) {
        unsigned char *d = row.data();
        for (int x = 0; x < w; x++) {
            const unsigned char *s = &px[((size_t)y * (size_t)w + (size_t)x) * (size_t)nch];
            unsigned char r = s[0], g = nch >= 3 ? s[1] : s[0], b = nch >= 3 ? s[2] : s[0];
            *d++ = b;
            *d++ = g;
            *d++ = r;
            if (alpha)
                *d++ = s[nch - 1];
        }
        o.put(row.data(), row.size());
    }
    if (!o.ok)
        why = strerror(errno);
    return o.ok;
}

// Binary PPM (P6), or PGM (P5) for grey; alpha is dropped.
bool write_ppm(FILE *f, const std::vector<unsigned char> &px, int w, int h, int nch,
               std::string &why)
{
    const bool grey = nch <= 2;
    Out o{f, true};
    char hdr[64];
    int n = snprintf(hdr, sizeof hdr, "P%c\n%d %d\n255\n", grey ? '5' : '6', w, h);
    o.put(hdr, (size_t)n);
    const int oc = grey ? 1 : 3;
    std::vector<unsigned char> row((size_t)w * (size_t)oc);
    for (int y = 0; y < h && o.ok; y++) {
        for (int x = 0; x < w; x++)
            for (int c = 0; c < oc; c++)
                row[(size_t)x * (size_t)oc + (size_t)c] =
                    px[((size_t)y * (size_t)w + (size_t)x) * (size_t)nch + (size_t)c];
        o.put(row.data(), row.size());
    }
    if (!o.ok)
        why = strerror(errno);
    return o.ok;
}

// ---- native PNG reader (8 and 16 bits, every colour type, not interlaced) --------------------

struct Bytes {
    const unsigned char *p;
    size_t n;
};

uint32_t rd32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | (uint32_t)p[3];
}

// 1: read; 0: a PNG this reader does not handle (the module is asked); -1: error (why set).
int read_png(const std::vector<unsigned char> &file, ImgBuf *img, std::string &why)
{
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (file.size() < 8 || memcmp(file.data(), sig, 8) != 0)
        return 0;
    size_t pos = 8;
    uint32_t w = 0, h = 0;
    int depth = 0, ctype = -1, interlace = 0;
    std::vector<unsigned char> idat, palette;
    bool seen_iend = false;
    while (pos + 12 <= file.size()) {
        uint32_t len = rd32(&file[pos]);
        if (len > file.size() - pos - 12) {
            why = "truncated PNG file";
            return -1;
        }
        const unsigned char *type = &file[pos + 4];
        const unsigned char *data = &file[pos + 8];
        if (!memcmp(type, "IHDR", 4) && len >= 13) {
            w = rd32(data);
            h = rd32(data + 4);
            depth = data[8];
            ctype = data[9];
            interlace = data[12];
        } else if (!memcmp(type, "PLTE", 4)) {
            palette.assign(data, data + len);
        } else if (!memcmp(type, "tRNS", 4)) {
            return 0;   // transparency keys: leave them to OpenImageIO
        } else if (!memcmp(type, "IDAT", 4)) {
            idat.insert(idat.end(), data, data + len);
        } else if (!memcmp(type, "IEND", 4)) {
            seen_iend = true;
            break;
        }
        pos += 12 + (size_t)len;
    }
    if (!seen_iend || w == 0 || h == 0) {
        why = "truncated PNG file";
        return -1;
    }
    if ((depth != 8 && depth != 16) || interlace || (ctype == 3 && depth != 8) ||
        (ctype != 0 && ctype != 2 && ctype != 3 && ctype != 4 && ctype != 6) ||
        w > 1u << 16 || h > 1u << 16)
        return 0;
    const int src_ch = ctype == 0 ? 1 : ctype == 2 ? 3 : ctype == 3 ? 1 : ctype == 4 ? 2 : 4;
    const int bpp = src_ch * depth / 8;
    const size_t stride = (size_t)w * (size_t)bpp;
    std::vector<unsigned char> raw((stride + 1) * h);
    uLongf rawlen = (uLongf)raw.size();
    if (uncompress(raw.data(), &rawlen, idat.data(), (uLong)idat.size()) != Z_OK ||
        rawlen != raw.size()) {
        why = "corrupt PNG image data";
        return -1;
    }
    // unfilter in place
    for (uint32_t y = 0; y < h; y++) {
        unsigned char *row = &raw[(size_t)y * (stride + 1)];
        unsigned char *cur = row + 1;
        const unsigned char *up = y ? &raw[(size_t)(y - 1) * (stride + 1) + 1] : nullptr;
        int ft = row[0];
        if (ft > 4) {
            why = "corrupt PNG image data";
            return -1;
        }
        for (size_t i = 0; i < stride; i++) {
            int a = i >= (size_t)bpp ? cur[i - (size_t)bpp] : 0;
            int b = up ? up[i] : 0;
            int c = (up && i >= (size_t)bpp) ? up[i - (size_t)bpp] : 0;
            int pred = 0;
            switch (ft) {
            case 1: pred = a; break;
            case 2: pred = b; break;
            case 3: pred = (a + b) / 2; break;
            case 4: {
                int p = a + b - c, pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
                pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
                break;
            }
            default: break;
            }
            cur[i] = (unsigned char)(cur[i] + pred);
        }
    }
    const int out_ch = ctype == 3 ? 3 : src_ch;
    float *pix = (float *)malloc((size_t)w * h * (size_t)out_ch * sizeof(float));
    if (!pix) {
        why = "out of memory";
        return -1;
    }
    const float scale = depth == 16 ? 1.0f / 65535.0f : 1.0f / 255.0f;
    for (uint32_t y = 0; y < h; y++) {
        const unsigned char *cur = &raw[(size_t)y * (stride + 1) + 1];
        for (uint32_t x = 0; x < w; x++) {
            float *d = pix + ((size_t)y * w + x) * (size_t)out_ch;
            if (ctype == 3) {
                size_t k = (size_t)cur[x] * 3;
                for (int c = 0; c < 3; c++)
                    d[c] = k + 2 < palette.size() ? palette[k + (size_t)c] * scale : 0.0f;
                continue;
            }
            for (int c = 0; c < src_ch; c++) {
                size_t i = ((size_t)x * (size_t)src_ch + (size_t)c) * (size_t)(depth / 8);
                unsigned v = depth == 16 ? (unsigned)cur[i] << 8 | cur[i + 1] : cur[i];
                d[c] = (float)v * scale;
            }
        }
    }
    img->width = (int)w;
    img->height = (int)h;
    img->channels = out_ch;
    img->pix = pix;
    return 1;
}

bool read_whole(const char *path, std::vector<unsigned char> &out, std::string &why)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        why = strerror(errno);
        return false;
    }
    unsigned char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        out.insert(out.end(), buf, buf + n);
    bool ok = !ferror(f);
    if (!ok)
        why = strerror(errno);
    fclose(f);
    return ok;
}

// ---- img.h ------------------------------------------------------------------------------------

int write_impl(const char *path, const ImgBuf *img, char *err, size_t errlen)
{
    if (!img || !img->pix || img->width <= 0 || img->height <= 0 || img->channels < 1 ||
        img->channels > 4) {
        set_err(err, errlen, "cannot write '%s': empty or invalid image", path);
        return -1;
    }
    const std::string ext = lower_ext(path);
    const bool native = ext == "png" || ext == "tga" || ext == "ppm" || ext == "pnm";
    const OiioModule *mod = nullptr;
    if (!native) {
        mod = module();
        if (!mod->write) {
            set_err(err, errlen, "cannot write '%s': %s", path, mod->error);
            return -1;
        }
    }
    const size_t n = (size_t)img->width * (size_t)img->height * (size_t)img->channels;
    std::vector<unsigned char> px;
    if (native) {
        px.resize(n);
        for (size_t i = 0; i < n; i++)
            px[i] = quantise8(img->pix[i]);
    }

    SignalGuard guard;
    int fd = -1;
    std::string tmp = make_temp(path, &fd);
    if (tmp.empty()) {
        set_err(err, errlen, "cannot write '%s': %s", path, strerror(errno));
        return -1;
    }
    bool ok;
    std::string why;
    if (native) {
        FILE *f = fdopen(fd, "wb");
        if (!f) {
            why = strerror(errno);
            close(fd);
            ok = false;
        } else {
            if (ext == "png")
                ok = write_png(f, px, img->width, img->height, img->channels, why);
            else if (ext == "tga")
                ok = write_tga(f, px, img->width, img->height, img->channels, why);
            else
                ok = write_ppm(f, px, img->width, img->height, img->channels, why);
            if (fclose(f) != 0 && ok) {
                why = strerror(errno);
                ok = false;
            }
        }
        if (!ok)
            set_err(err, errlen, "cannot write '%s': %s", path, why.c_str());
    } else {
        close(fd);
        ok = mod->write(path, tmp.c_str(), img, err, errlen) == 0;
    }
    if (!ok) {
        unlink(tmp.c_str());
        return -1;
    }
    if (rename(tmp.c_str(), path) != 0) {
        int e = errno;
        unlink(tmp.c_str());
        set_err(err, errlen, "cannot write '%s': %s", path, strerror(e));
        return -1;
    }
    return 0;
}

int read_impl(const char *path, ImgBuf *img, char *err, size_t errlen)
{
    std::vector<unsigned char> file;
    std::string why;
    if (!read_whole(path, file, why)) {
        set_err(err, errlen, "cannot read '%s': %s", path, why.c_str());
        return -1;
    }
    int r = read_png(file, img, why);
    if (r > 0)
        return 0;
    if (r < 0) {
        set_err(err, errlen, "cannot read '%s': %s", path, why.c_str());
        return -1;
    }
    const OiioModule *mod = module();
    if (!mod->read) {
        set_err(err, errlen, "cannot read '%s': %s", path, mod->error);
        return -1;
    }
    return mod->read(path, img, err, errlen);
}

// Heat colour of t in [0,1]: black, red, yellow, white.
void heat(double t, float *rgb)
{
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    rgb[0] = (float)(t < 1.0 / 3 ? t * 3 : 1.0);
    rgb[1] = (float)(t < 1.0 / 3 ? 0.0 : t < 2.0 / 3 ? (t - 1.0 / 3) * 3 : 1.0);
    rgb[2] = (float)(t < 2.0 / 3 ? 0.0 : (t - 2.0 / 3) * 3);
}

int compare_impl(const ImgBuf *a, const ImgBuf *b, double thresh, ImgDiff *out,
                 const char *heat_path, char *err, size_t errlen)
{
    if (!a || !b || !a->pix || !b->pix || a->channels < 1 || b->channels < 1) {
        set_err(err, errlen, "cannot compare: empty image");
        return -1;
    }
    if (a->width != b->width || a->height != b->height) {
        set_err(err, errlen, "cannot compare: images differ in size (%dx%d and %dx%d)", a->width,
                a->height, b->width, b->height);
        return -1;
    }
    const size_t np = (size_t)a->width * (size_t)a->height;
    std::vector<float> hp;
    if (heat_path)
        hp.resize(np * 3);
    double sq = 0, maxe = 0;
    long off = 0;
    for (size_t i = 0; i < np; i++) {
        const float *pa = a->pix + i * (size_t)a->channels;
        const float *pb = b->pix + i * (size_t)b->channels;
        double pmax = 0;
        for (int c = 0; c < 3; c++) {   // RGB; grey counts as R=G=B; alpha is not compared
            double va = a->channels >= 3 ? pa[c] : pa[0];
            double vb = b->channels >= 3 ? pb[c] : pb[0];
            double d = fabs(va - vb);
            sq += d * d;
            if (d > pmax)
                pmax = d;
        }
        if (pmax > maxe)
            maxe = pmax;
        if (pmax > thresh)
            off++;
        if (heat_path)
            heat(pmax * 4.0, &hp[i * 3]);   // 0.25 off is white-hot
    }
    ImgDiff d;
    d.rms = np ? sqrt(sq / ((double)np * 3.0)) : 0.0;
    d.psnr = d.rms > 0.0 ? 20.0 * log10(1.0 / d.rms) : INFINITY;
    d.max_err = maxe;
    d.pixels_off = off;
    d.frac_off = np ? (double)off / (double)np : 0.0;
    if (out)
        *out = d;
    if (heat_path) {
        ImgBuf h;
        h.width = a->width;
        h.height = a->height;
        h.channels = 3;
        h.pix = hp.data();
        if (write_impl(heat_path, &h, err, errlen) != 0)
            return -1;
    }
    return 0;
}

} // namespace

extern "C" int img_write(const char *path, const ImgBuf *img, char *err, size_t errlen)
{
    try {
        return write_impl(path, img, err, errlen);
    } catch (const std::exception &e) {
        set_err(err, errlen, "cannot write '%s': %s", path, e.what());
    } catch (...) {
        set_err(err, errlen, "cannot write '%s': unexpected error", path);
    }
    return -1;
}

extern "C" int img_read(const char *path, ImgBuf *img, char *err, size_t errlen)
{
    try {
        img->width = img->height = img->channels = 0;
        img->pix = nullptr;
        return read_impl(path, img, err, errlen);
    } catch (const std::exception &e) {
        set_err(err, errlen, "cannot read '%s': %s", path, e.what());
    } catch (...) {
        set_err(err, errlen, "cannot read '%s': unexpected error", path);
    }
    return -1;
}

extern "C" void img_free(ImgBuf *img)
{
    if (!img)
        return;
    free(img->pix);
    img->pix = nullptr;
    img->width = img->height = img->channels = 0;
}

extern "C" int img_compare(const ImgBuf *a, const ImgBuf *b, double thresh, ImgDiff *out,
                           const char *heat_path, char *err, size_t errlen)
{
    try {
        return compare_impl(a, b, thresh, out, heat_path, err, errlen);
    } catch (const std::exception &e) {
        set_err(err, errlen, "cannot compare: %s", e.what());
    } catch (...) {
        set_err(err, errlen, "cannot compare: unexpected error");
    }
    return -1;
}

#endif
