// img.cpp — the one C++ file, built only as the module prt-oiio.so: image read, write and compare, filtered texture lookups, all by OpenImageIO.
//
// prt does not link this (nor OpenImageIO): render/img_load.c dlopen()s prt-oiio.so and calls
// the three C entry points at the end, which implement img.h's img_write, img_read and
// img_compare. Every exception is caught there, at the boundary.
// Writes go to a temporary in the same directory (created exclusively, the extension kept),
// renamed over the target only when complete; the signals that end a process are blocked
// meanwhile so that an interrupt cannot leave the temporary behind.
// Filtered lookups (img_texture*, added by H19) go through one TextureSystem per process; the
// images prt hands over live in memory and reach the TextureSystem's cache through a small
// ImageInput ("prtmem") that serves them, so that OIIO makes their MIP levels on the fly.

#include "render/img.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <exception>
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include <fcntl.h>
#include <pthread.h>
#include <unistd.h>

using namespace OIIO;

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

// Blocks the signals that end a process while the temporary is written and renamed; a pending
// signal is delivered when the mask is restored.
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

// Makes a temporary file beside path, DIR/.NAME.prt-PID-N.EXT (the extension kept so that a
// writer that looks at the name sees the right one), created exclusively with the umask's mode.
std::string make_temp(const char *path)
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
        int fd = open(t.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            close(fd);
            return t;
        }
        if (errno != EEXIST)
            return std::string();
    }
    errno = EEXIST;
    return std::string();
}

// Writes img to tmp in the format that path's extension names. 8-bit formats get UINT8, which
// OpenImageIO converts from the floats by clamping to [0,1] and rounding to nearest.
int write_tmp(const char *path, const char *tmp, const ImgBuf *img, char *err, size_t errlen)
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
    const float *data = img->pix;
    std::vector<float> clean;
    const size_t nval = (size_t)img->width * (size_t)img->height * (size_t)img->channels;
    if (fl) {       // float formats keep the values; only non-finite ones become 0
        clean.assign(img->pix, img->pix + nval);
        for (float &v : clean)
            if (!std::isfinite(v))
                v = 0.0f;
        data = clean.data();
    }
    const stride_t xstride = (stride_t)img->channels * (stride_t)sizeof(float);
    bool ok = out->open(tmp, spec);
    if (ok)
        ok = out->write_image(TypeDesc::FLOAT, data, xstride);
    if (ok)
        ok = out->close();
    if (!ok) {
        std::string e = first_line(out->geterror());
        set_err(err, errlen, "cannot write '%s': %s", path, e.empty() ? "write failed" : e.c_str());
        return -1;
    }
    return 0;
}

int write_impl(const char *path, const ImgBuf *img, char *err, size_t errlen)
{
    if (!img || !img->pix || img->width <= 0 || img->height <= 0 || img->channels < 1 ||
        img->channels > 4) {
        set_err(err, errlen, "cannot write '%s': empty or invalid image", path);
        return -1;
    }
    SignalGuard guard;
    std::string tmp = make_temp(path);
    if (tmp.empty()) {
        set_err(err, errlen, "cannot write '%s': %s", path, strerror(errno));
        return -1;
    }
    if (write_tmp(path, tmp.c_str(), img, err, errlen) != 0) {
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

// Reads up to four channels as floats, no colour conversion, no premultiplication.
int read_impl(const char *path, ImgBuf *img, char *err, size_t errlen)
{
    img->width = img->height = img->channels = 0;
    img->pix = nullptr;
    int fd = open(path, O_RDONLY | O_CLOEXEC);   // the system's reason when it is unreadable
    if (fd < 0) {
        set_err(err, errlen, "cannot read '%s': %s", path, strerror(errno));
        return -1;
    }
    close(fd);
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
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

// An ImageBuf over the RGB of img: wraps the caller's pixels when they have three channels or
// more (only the first three are looked at), else a grey copy as R=G=B into keep.
ImageBuf rgb_view(const ImgBuf *img, std::vector<float> &keep)
{
    if (img->channels >= 3) {
        ImageSpec spec(img->width, img->height, img->channels, TypeDesc::FLOAT);
        return ImageBuf(spec, (void *)img->pix);   // read only
    }
    const size_t np = (size_t)img->width * (size_t)img->height;
    keep.resize(np * 3);
    for (size_t i = 0; i < np; i++)
        for (int c = 0; c < 3; c++)
            keep[i * 3 + (size_t)c] = img->pix[i * (size_t)img->channels];
    ImageSpec spec(img->width, img->height, 3, TypeDesc::FLOAT);
    return ImageBuf(spec, keep.data());
}

int compare_impl(const ImgBuf *a, const ImgBuf *b, double thresh, ImgDiff *out,
                 const char *heat_path, char *err, size_t errlen)
{
    if (!a || !b || !a->pix || !b->pix || a->channels < 1 || b->channels < 1 ||
        a->channels > 4 || b->channels > 4) {
        set_err(err, errlen, "cannot compare: empty image");
        return -1;
    }
    if (a->width != b->width || a->height != b->height) {
        set_err(err, errlen, "cannot compare: images differ in size (%dx%d and %dx%d)", a->width,
                a->height, b->width, b->height);
        return -1;
    }
    std::vector<float> ka, kb;
    ImageBuf A = rgb_view(a, ka), B = rgb_view(b, kb);
    ROI roi(0, a->width, 0, a->height, 0, 1, 0, 3);   // RGB; alpha is not compared
    ImageBufAlgo::CompareResults r =
        ImageBufAlgo::compare(A, B, (float)thresh, (float)thresh, roi);
    // (r.error only says that some pixel failed the threshold; a real failure leaves a message)
    std::string cerr = first_line(A.has_error() ? A.geterror()
                                  : B.has_error() ? B.geterror() : OIIO::geterror());
    if (!cerr.empty()) {
        set_err(err, errlen, "cannot compare: %s", cerr.c_str());
        return -1;
    }
    const double np = (double)a->width * (double)a->height;
    ImgDiff d;
    d.rms = r.rms_error;
    d.psnr = d.rms > 0.0 ? 20.0 * log10(1.0 / d.rms) : INFINITY;
    d.max_err = r.maxerror;
    d.pixels_off = (long)r.nfail;
    d.frac_off = np > 0 ? (double)r.nfail / np : 0.0;
    if (out)
        *out = d;
    if (!heat_path)
        return 0;
    // Heat map of the largest RGB difference per pixel: black, red, yellow, white at 0.25 off.
    ImageBuf diff = ImageBufAlgo::absdiff(A, B, roi);
    ImageBuf hot = ImageBufAlgo::mul(ImageBufAlgo::maxchan(diff), 4.0f);
    static const float knots[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 1, 1, 1};
    ImageBuf map = ImageBufAlgo::color_map(hot, 0, 4, 3, knots);
    if (diff.has_error() || hot.has_error() || map.has_error()) {
        std::string e = first_line(map.has_error() ? map.geterror()
                                   : hot.has_error() ? hot.geterror() : diff.geterror());
        set_err(err, errlen, "cannot write '%s': %s", heat_path, e.c_str());
        return -1;
    }
    std::vector<float> hp((size_t)np * 3);
    if (!map.get_pixels(ROI(0, a->width, 0, a->height, 0, 1, 0, 3), TypeDesc::FLOAT, hp.data())) {
        set_err(err, errlen, "cannot write '%s': %s", heat_path, first_line(map.geterror()).c_str());
        return -1;
    }
    ImgBuf h;
    h.width = a->width;
    h.height = a->height;
    h.channels = 3;
    h.pix = hp.data();
    return write_impl(heat_path, &h, err, errlen);
}

// ---- filtered texture lookups ---------------------------------------------------------------
//
// Process-wide state, by nature: one TextureSystem (OIIO's shared one is not used, so that
// nothing else in the process changes its settings) and the registry of in-memory images,
// which the "prtmem" ImageInput looks names up in when the cache opens one. Both are created
// on first use and live until the process ends (the TextureSystem is never destroyed: its
// per-thread data may still be referenced by exiting render threads).

struct MemPixels {
    int width, height, channels;
    std::vector<float> pix;
};

struct TexRegistry {
    std::mutex lock;
    std::unordered_map<std::string, std::shared_ptr<const MemPixels>> images;
    std::atomic<unsigned long> next_id{0};
};

TexRegistry &registry()
{
    static TexRegistry *r = new TexRegistry;   // never destroyed (see above)
    return *r;
}

std::shared_ptr<const MemPixels> find_pixels(const std::string &name)
{
    TexRegistry &r = registry();
    std::lock_guard<std::mutex> g(r.lock);
    auto it = r.images.find(name);
    return it == r.images.end() ? nullptr : it->second;
}

// Serves one registered image, untiled and without MIP levels: the ImageCache tiles it and
// (automip) computes the coarser levels itself. The cache serialises calls on one input.
class MemInput final : public ImageInput {
public:
    const char *format_name() const override { return "prtmem"; }
    bool open(const std::string &name, ImageSpec &newspec) override
    {
        px = find_pixels(name);
        if (!px) {
            errorf("no such in-memory image \"%s\"", name);
            return false;
        }
        m_spec = ImageSpec(px->width, px->height, px->channels, TypeDesc::FLOAT);
        m_spec.alpha_channel = -1;      // filter every channel alike (straight values)
        m_spec.attribute("oiio:ColorSpace", "linear");
        newspec = m_spec;
        return true;
    }
    bool close() override
    {
        px.reset();
        return true;
    }
    bool read_native_scanline(int subimage, int miplevel, int y, int z, void *data) override
    {
        if (!px || subimage != 0 || miplevel != 0 || z != 0 || y < 0 || y >= px->height)
            return false;
        const size_t row = (size_t)px->width * (size_t)px->channels;
        memcpy(data, px->pix.data() + (size_t)y * row, row * sizeof(float));
        return true;
    }
    bool read_native_scanlines(int subimage, int miplevel, int ybegin, int yend, int z,
                               void *data) override
    {
        if (!px || subimage != 0 || miplevel != 0 || z != 0 || ybegin < 0 || yend > px->height ||
            ybegin > yend)
            return false;
        const size_t row = (size_t)px->width * (size_t)px->channels;
        memcpy(data, px->pix.data() + (size_t)ybegin * row,
               (size_t)(yend - ybegin) * row * sizeof(float));
        return true;
    }

private:
    std::shared_ptr<const MemPixels> px;
};

ImageInput *make_mem_input() { return new MemInput; }

TextureSystem *texsys()
{
    static std::once_flag once;
    static TextureSystem *ts = nullptr;
    std::call_once(once, [] {
        ts = TextureSystem::create(false);
        ts->attribute("automip", 1);            // MIP levels made on the fly from plain images
        ts->attribute("autotile", 64);          // untiled images cached in 64x64 tiles
        ts->attribute("accept_untiled", 1);
        ts->attribute("accept_unmipped", 1);
        ts->attribute("gray_to_rgb", 1);
        ts->attribute("max_memory_MB", 256.0f);
        ts->attribute("max_errors_per_file", 1);
    });
    return ts;
}

struct TexHandle {
    std::string name;
    ustring uname;
    TextureSystem::TextureHandle *handle;
};

TextureOpt::Wrap wrap_mode(int wrap)
{
    switch (wrap) {
    case IMG_WRAP_CLAMP: return TextureOpt::WrapClamp;
    case IMG_WRAP_BLACK: return TextureOpt::WrapBlack;
    default: return TextureOpt::WrapPeriodic;
    }
}

void tex_opt(TextureOpt &opt, int wrap)
{
    opt.swrap = opt.twrap = wrap_mode(wrap);
    opt.mipmode = TextureOpt::MipModeAniso;     // elliptical footprints (grazing floors)
    opt.interpmode = TextureOpt::InterpBilinear;
    opt.anisotropic = 16;
    opt.fill = 0.0f;
}

TextureSystem::Perthread *thread_info(TextureSystem *ts)
{
    static thread_local TextureSystem::Perthread *pt = nullptr;
    if (!pt)
        pt = ts->get_perthread_info();
    return pt;
}

void *texture_new_impl(const ImgBuf *img, char *err, size_t errlen)
{
    if (!img || !img->pix || img->width <= 0 || img->height <= 0 || img->channels < 1 ||
        img->channels > 4) {
        set_err(err, errlen, "cannot make a texture: empty or invalid image");
        return nullptr;
    }
    auto px = std::make_shared<MemPixels>();
    px->width = img->width;
    px->height = img->height;
    px->channels = img->channels;
    px->pix.assign(img->pix,
                   img->pix + (size_t)img->width * (size_t)img->height * (size_t)img->channels);
    TexRegistry &r = registry();
    std::unique_ptr<TexHandle> t(new TexHandle);
    t->name = "prtmem:" + std::to_string(r.next_id.fetch_add(1)) + ".prtmem";
    t->uname = ustring(t->name);
    {
        std::lock_guard<std::mutex> g(r.lock);
        r.images[t->name] = px;
    }
    TextureSystem *ts = texsys();
    ImageCache *ic = ts->imagecache();
    if (!ic || !ic->add_file(t->uname, make_mem_input) ||
        !(t->handle = ts->get_texture_handle(t->uname))) {
        std::string e = first_line(ts->geterror());
        set_err(err, errlen, "cannot make a texture: %s", e.empty() ? "texture system error" : e.c_str());
        std::lock_guard<std::mutex> g(r.lock);
        r.images.erase(t->name);
        return nullptr;
    }
    return t.release();
}

// OpenImageIO's anisotropic filter spreads wider along the major axis than the derivatives say
// once the footprint is elongated (measured with a step edge, as the standard deviation of the
// filter turned into a box width: x0.9 at a ratio of 2, x1.35 at 4, x1.6 at 8, x1.7 at 16;
// across, and for round footprints, it is x1.0). prt's footprints are one pixel, a box, so the
// major axis is shortened to the ratio that OIIO turns into the wanted one (table below,
// linear in between; beyond 28 OIIO's cap of 16 probes takes over).
void correct_aniso(float &dsdx, float &dtdx, float &dsdy, float &dtdy)
{
    static const float want[] = {1.0f, 2.0f, 4.0f, 8.0f, 16.0f, 28.0f};
    static const float give[] = {1.0f, 2.05f, 3.2f, 5.3f, 9.6f, 16.0f};
    const float la = std::sqrt(dsdx * dsdx + dtdx * dtdx), lb = std::sqrt(dsdy * dsdy + dtdy * dtdy);
    const float lmin = std::min(la, lb), lmax = std::max(la, lb);
    if (!(lmin > 0.0f) || lmax <= 2.0f * lmin)
        return;
    const float r = lmax / lmin;
    float g = r * give[5] / want[5];
    for (int i = 1; i < 6; i++)
        if (r <= want[i]) {
            const float f = (r - want[i - 1]) / (want[i] - want[i - 1]);
            g = give[i - 1] + f * (give[i] - give[i - 1]);
            break;
        }
    const float k = g / r;
    if (la > lb) {
        dsdx *= k;
        dtdx *= k;
    } else {
        dsdy *= k;
        dtdy *= k;
    }
}

int texture_impl(void *vt, int wrap, float s, float t, float dsdx, float dtdx, float dsdy,
                 float dtdy, int nchannels, float *out)
{
    TexHandle *h = (TexHandle *)vt;
    correct_aniso(dsdx, dtdx, dsdy, dtdy);
    TextureSystem *ts = texsys();
    TextureOpt opt;
    tex_opt(opt, wrap);
    if (ts->texture(h->handle, thread_info(ts), opt, s, t, dsdx, dtdx, dsdy, dtdy, nchannels, out))
        return 0;
    ts->geterror();     // drop the message: a render would repeat it for every pixel
    for (int c = 0; c < nchannels; c++)
        out[c] = 0.0f;
    return -1;
}

int texture_file_impl(const char *path, int wrap, float s, float t, float dsdx, float dtdx,
                      float dsdy, float dtdy, int nchannels, float *out, char *err, size_t errlen)
{
    TextureSystem *ts = texsys();
    TextureOpt opt;
    tex_opt(opt, wrap);
    correct_aniso(dsdx, dtdx, dsdy, dtdy);
    if (ts->texture(ustring(path), opt, s, t, dsdx, dtdx, dsdy, dtdy, nchannels, out))
        return 0;
    std::string e = first_line(ts->geterror());
    set_err(err, errlen, "cannot read '%s': %s", path, e.empty() ? "texture lookup failed" : e.c_str());
    for (int c = 0; c < nchannels; c++)
        out[c] = 0.0f;
    return -1;
}

void texture_free_impl(void *vt)
{
    TexHandle *h = (TexHandle *)vt;
    {
        TexRegistry &r = registry();
        std::lock_guard<std::mutex> g(r.lock);
        r.images.erase(h->name);
    }
    texsys()->invalidate(h->uname, true);
    delete h;
}

} // namespace

// ---- the module's entry points (looked up by render/img_load.c) ------------------------------

extern "C" __attribute__((visibility("default"))) int prt_oiio_write(const char *path,
                                                                     const ImgBuf *img, char *err,
                                                                     size_t errlen)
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

extern "C" __attribute__((visibility("default"))) int prt_oiio_read(const char *path, ImgBuf *img,
                                                                    char *err, size_t errlen)
{
    try {
        return read_impl(path, img, err, errlen);
    } catch (const std::exception &e) {
        set_err(err, errlen, "cannot read '%s': %s", path, e.what());
    } catch (...) {
        set_err(err, errlen, "cannot read '%s': unexpected error", path);
    }
    free(img->pix);
    img->pix = nullptr;
    img->width = img->height = img->channels = 0;
    return -1;
}

extern "C" __attribute__((visibility("default"))) int
prt_oiio_compare(const ImgBuf *a, const ImgBuf *b, double thresh, ImgDiff *out,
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

// Added by H19: filtered lookups (img_texture_new, img_texture, img_texture_file, img_texture_free).
extern "C" __attribute__((visibility("default"))) void *prt_oiio_texture_new(const ImgBuf *img,
                                                                           char *err,
                                                                           size_t errlen)
{
    try {
        return texture_new_impl(img, err, errlen);
    } catch (const std::exception &e) {
        set_err(err, errlen, "cannot make a texture: %s", e.what());
    } catch (...) {
        set_err(err, errlen, "cannot make a texture: unexpected error");
    }
    return nullptr;
}

extern "C" __attribute__((visibility("default"))) int
prt_oiio_texture(void *tex, int wrap, float s, float t, float dsdx, float dtdx, float dsdy,
                 float dtdy, int nchannels, float *out)
{
    try {
        return texture_impl(tex, wrap, s, t, dsdx, dtdx, dsdy, dtdy, nchannels, out);
    } catch (...) {
        for (int c = 0; c < nchannels; c++)
            out[c] = 0.0f;
    }
    return -1;
}

extern "C" __attribute__((visibility("default"))) int
prt_oiio_texture_file(const char *path, int wrap, float s, float t, float dsdx, float dtdx,
                      float dsdy, float dtdy, int nchannels, float *out, char *err, size_t errlen)
{
    try {
        return texture_file_impl(path, wrap, s, t, dsdx, dtdx, dsdy, dtdy, nchannels, out, err,
                                 errlen);
    } catch (const std::exception &e) {
        set_err(err, errlen, "cannot read '%s': %s", path, e.what());
    } catch (...) {
        set_err(err, errlen, "cannot read '%s': unexpected error", path);
    }
    for (int c = 0; c < nchannels; c++)
        out[c] = 0.0f;
    return -1;
}

extern "C" __attribute__((visibility("default"))) void prt_oiio_texture_free(void *tex)
{
    try {
        if (tex)
            texture_free_impl(tex);
    } catch (...) {
    }
}
