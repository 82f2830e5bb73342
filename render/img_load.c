/* img_load.c — img.h for libprt.a: loads the OpenImageIO module prt-oiio.so (render/img.cpp) and forwards to it (images and filtered texture lookups). */
/*
 * prt does not link OpenImageIO: Debian's libOpenImageIO pulls in ~260 shared libraries whose
 * loading costs 0.5-2 s, while a small render takes milliseconds. Every image is still read,
 * written and compared by OpenImageIO, through the module, which is dlopen()ed once per
 * process: either by img_preload() on a background thread (so that the load overlaps parsing
 * and tracing), or by the first img_* call. Every img_* call waits for that load to end.
 *
 * The module's handle and entry points are the one piece of process-wide state here: a
 * module is loaded once per process by nature. It is written only by the loader, under
 * img_lock, and read only after img_state has become IMG_LOADED under that lock.
 *
 * Module search: $PRT_OIIO_MODULE when set (then only that file), else prt-oiio.so beside
 * the executable (/proc/self/exe) or up to two directories above it (the build tree, for
 * tests/cli/img_test), else $(pkglibdir)/prt-oiio.so.
 */
#include "render/img.h"

#include <dlfcn.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef PRT_PKGLIBDIR
#define PRT_PKGLIBDIR "/usr/local/lib/prt"
#endif

#define IMG_MODULE "prt-oiio.so"

typedef int (*ImgWriteFn)(const char *, const ImgBuf *, char *, size_t);
typedef int (*ImgReadFn)(const char *, ImgBuf *, char *, size_t);
typedef int (*ImgCompareFn)(const ImgBuf *, const ImgBuf *, double, ImgDiff *, const char *,
                            char *, size_t);
/* filtered lookups (H19); optional: a module without them still reads and writes images */
typedef void *(*ImgTexNewFn)(const ImgBuf *, char *, size_t);
typedef int (*ImgTexFn)(void *, int, float, float, float, float, float, float, int, float *);
typedef int (*ImgTexFileFn)(const char *, int, float, float, float, float, float, float, int,
                            float *, char *, size_t);
typedef void (*ImgTexFreeFn)(void *);

enum { IMG_IDLE, IMG_LOADING, IMG_LOADED };

typedef struct ImgModule {
    ImgWriteFn write;       /* all three set, or all NULL with error[] saying why */
    ImgReadFn read;
    ImgCompareFn compare;
    ImgTexNewFn tex_new;    /* these four all set or all NULL (an older module) */
    ImgTexFn tex;
    ImgTexFileFn tex_file;
    ImgTexFreeFn tex_free;
    char error[1200];
} ImgModule;

/* What img_texture_new hands out: the module's handle with the lookup function beside it, so
 * that a lookup (millions per render) needs no lock: holding a texture proves that the
 * module is loaded. */
struct ImgTexture {
    void *mod;
    ImgTexFn lookup;
};

static pthread_mutex_t img_lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t img_loaded = PTHREAD_COND_INITIALIZER;
static int img_state = IMG_IDLE;
static ImgModule img_module;
/* The loader thread, joinable: img_preload_wait() joins it, so that the thread has ended, and
 * the thread-local destructors the libraries registered have run, before the process exits
 * (log4cplus, loaded with OpenImageIO, crashes when its exit handler and the loader thread's
 * TSD destructor run at once). */
static pthread_t img_loader;
static int img_loader_live;     /* started and not joined yet; under img_lock */

static void set_err(char *err, size_t errlen, const char *msg)
{
    if (err && errlen > 0)
        snprintf(err, errlen, "%s", msg);
}

/* Opens one candidate; returns the handle or NULL with the loader's message in why. */
static void *try_open(const char *path, char *why, size_t whylen)
{
    dlerror();
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *e = dlerror();
        snprintf(why, whylen, "%s", e ? e : "cannot load it");
    }
    return h;
}

/* Finds and opens the module: fills m (entry points, or the reason it failed). */
static void load_module(ImgModule *m)
{
    char why[1024] = "";
    void *h = NULL;
    const char *env = getenv("PRT_OIIO_MODULE");
    if (env && *env) {
        h = try_open(env, why, sizeof why);
    } else {
        char cand[4096 + sizeof IMG_MODULE + 1];
        char dir[4096];
        ssize_t n = readlink("/proc/self/exe", dir, sizeof dir - 1);
        int found_file = 0;     /* a candidate existed but did not load: keep its reason */
        if (n > 0) {
            dir[n] = '\0';
            for (int up = 0; up < 3 && !h; up++) {  /* beside prt, or up to two levels above */
                char *s = strrchr(dir, '/');
                if (!s)
                    break;
                *s = '\0';
                snprintf(cand, sizeof cand, "%s/" IMG_MODULE, dir);
                if (access(cand, F_OK) != 0)
                    continue;
                char w[sizeof why];
                h = try_open(cand, w, sizeof w);
                if (!h && !found_file) {
                    memcpy(why, w, sizeof why);
                    found_file = 1;
                }
            }
        }
        if (!h) {
            char w[sizeof why];
            h = try_open(PRT_PKGLIBDIR "/" IMG_MODULE, w, sizeof w);
            if (!h && !found_file)
                memcpy(why, w, sizeof why);
        }
    }
    if (h) {
        dlerror();
        m->write = (ImgWriteFn)dlsym(h, "prt_oiio_write");
        m->read = m->write ? (ImgReadFn)dlsym(h, "prt_oiio_read") : NULL;
        m->compare = m->read ? (ImgCompareFn)dlsym(h, "prt_oiio_compare") : NULL;
        if (m->compare) {
            m->tex_new = (ImgTexNewFn)dlsym(h, "prt_oiio_texture_new");
            m->tex = (ImgTexFn)dlsym(h, "prt_oiio_texture");
            m->tex_file = (ImgTexFileFn)dlsym(h, "prt_oiio_texture_file");
            m->tex_free = (ImgTexFreeFn)dlsym(h, "prt_oiio_texture_free");
            if (!m->tex_new || !m->tex || !m->tex_file || !m->tex_free) {
                m->tex_new = NULL;
                m->tex = NULL;
                m->tex_file = NULL;
                m->tex_free = NULL;
            }
            return;
        }
        const char *e = dlerror();     /* about the first entry point that is missing */
        snprintf(why, sizeof why, "%s", e ? e : "not a prt image module");
        m->write = NULL;
        m->read = NULL;
        m->compare = NULL;
        dlclose(h);
    }
    snprintf(m->error, sizeof m->error, "cannot load the image module " IMG_MODULE ": %s", why);
}

static void finish_load(void)
{
    pthread_mutex_lock(&img_lock);
    img_state = IMG_LOADED;
    pthread_cond_broadcast(&img_loaded);
    pthread_mutex_unlock(&img_lock);
}

static void *loader_thread(void *arg)
{
    (void)arg;
    load_module(&img_module);
    finish_load();
    return NULL;
}

void img_preload(void)
{
    pthread_mutex_lock(&img_lock);
    if (img_state != IMG_IDLE) {
        pthread_mutex_unlock(&img_lock);
        return;
    }
    img_state = IMG_LOADING;
    pthread_mutex_unlock(&img_lock);

    /* The loader takes no signals: they stay with the threads that handle them. */
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_SETMASK, &all, &old);
    pthread_attr_t attr;
    pthread_t t;
    int started = 0;
    if (pthread_attr_init(&attr) == 0) {
        started = pthread_create(&t, &attr, loader_thread, NULL) == 0;
        pthread_attr_destroy(&attr);
    }
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (started) {
        pthread_mutex_lock(&img_lock);
        img_loader = t;
        img_loader_live = 1;
        pthread_mutex_unlock(&img_lock);
    }
    if (!started) {             /* no thread: load here and now */
        load_module(&img_module);
        finish_load();
    }
}

void img_preload_wait(void)
{
    pthread_mutex_lock(&img_lock);
    while (img_state == IMG_LOADING)
        pthread_cond_wait(&img_loaded, &img_lock);
    int join = img_loader_live;
    img_loader_live = 0;
    pthread_t t = img_loader;
    pthread_mutex_unlock(&img_lock);
    if (join)
        pthread_join(t, NULL);
}

/* The loaded module (loading it now when nobody has started to), or NULL with err set. */
static const ImgModule *module(char *err, size_t errlen)
{
    pthread_mutex_lock(&img_lock);
    int load_here = img_state == IMG_IDLE;
    if (load_here)
        img_state = IMG_LOADING;
    while (!load_here && img_state == IMG_LOADING)
        pthread_cond_wait(&img_loaded, &img_lock);
    pthread_mutex_unlock(&img_lock);
    if (load_here) {
        load_module(&img_module);
        finish_load();
    }
    if (!img_module.write) {
        set_err(err, errlen, img_module.error);
        return NULL;
    }
    return &img_module;
}

int img_write(const char *path, const ImgBuf *img, char *err, size_t errlen)
{
    const ImgModule *m = module(err, errlen);
    return m ? m->write(path, img, err, errlen) : -1;
}

int img_read(const char *path, ImgBuf *img, char *err, size_t errlen)
{
    if (img) {
        img->width = img->height = img->channels = 0;
        img->pix = NULL;
    }
    const ImgModule *m = module(err, errlen);
    return m ? m->read(path, img, err, errlen) : -1;
}

int img_compare(const ImgBuf *a, const ImgBuf *b, double thresh, ImgDiff *out,
                const char *heat_path, char *err, size_t errlen)
{
    const ImgModule *m = module(err, errlen);
    return m ? m->compare(a, b, thresh, out, heat_path, err, errlen) : -1;
}

static const char no_texture_fns[] =
    "cannot make a texture: the image module " IMG_MODULE " has no texture functions (rebuild it)";

ImgTexture *img_texture_new(const ImgBuf *img, char *err, size_t errlen)
{
    const ImgModule *m = module(err, errlen);
    if (!m)
        return NULL;
    if (!m->tex_new) {
        set_err(err, errlen, no_texture_fns);
        return NULL;
    }
    ImgTexture *t = malloc(sizeof *t);
    if (!t) {
        set_err(err, errlen, "cannot make a texture: out of memory");
        return NULL;
    }
    t->mod = m->tex_new(img, err, errlen);
    if (!t->mod) {
        free(t);
        return NULL;
    }
    t->lookup = m->tex;
    return t;
}

int img_texture(const ImgTexture *tex, int wrap, float s, float t, float dsdx, float dtdx,
                float dsdy, float dtdy, int nchannels, float *out)
{
    if (!tex) {
        for (int c = 0; c < nchannels; c++)
            out[c] = 0.0f;
        return -1;
    }
    return tex->lookup(tex->mod, wrap, s, t, dsdx, dtdx, dsdy, dtdy, nchannels, out);
}

int img_texture_file(const char *path, int wrap, float s, float t, float dsdx, float dtdx,
                     float dsdy, float dtdy, int nchannels, float *out, char *err, size_t errlen)
{
    const ImgModule *m = module(err, errlen);
    if (m && !m->tex_file)
        set_err(err, errlen, no_texture_fns);
    if (!m || !m->tex_file) {
        for (int c = 0; c < nchannels; c++)
            out[c] = 0.0f;
        return -1;
    }
    return m->tex_file(path, wrap, s, t, dsdx, dtdx, dsdy, dtdy, nchannels, out, err, errlen);
}

void img_texture_free(ImgTexture *tex)
{
    if (!tex)
        return;
    const ImgModule *m = module(NULL, 0);   /* loaded: tex came from it */
    if (m && m->tex_free)
        m->tex_free(tex->mod);
    free(tex);
}

/* Pixels are malloc()ed (by the module, with the same C library): no need for the module. */
void img_free(ImgBuf *img)
{
    if (!img)
        return;
    free(img->pix);
    img->pix = NULL;
    img->width = img->height = img->channels = 0;
}
