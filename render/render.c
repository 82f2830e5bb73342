/* render.c — rt_render: what the scene needs, tiles over pthreads, deterministic output, progress and statistics. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "render/trace.h"
#include "render/focal_blur.h"

void rt_options_default(RtOptions *o)
{
    memset(o, 0, sizeof *o);
    o->width = 320;
    o->height = 240;
    o->antialias = 0;
    o->aa_threshold = 0.3;
    o->aa_method = 1;
    o->aa_depth = 3;
    o->jitter = 1;
    o->jitter_amount = 1.0;
    o->threads = 0;
    o->display_gamma = 2.2;
    o->file_gamma = 0.0;
    o->alpha = 0;
    o->cancel = NULL;
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* ---- what the scene uses ------------------------------------------------------------------ */

typedef struct Needs { int reflect, transmit; } Needs;

static void needs_texture(const RgTexture *tx, Needs *n)
{
    for (; tx; tx = tx->next_layer) {
        if (tx->tmap) {                 /* texture map: assume the worst */
            n->reflect = n->transmit = 1;
            continue;
        }
        const RgFinish *f = tx->finish;
        if (f) {
            RgColor a = f->reflection_max, b = f->reflection_min;
            if (a.r != 0 || a.g != 0 || a.b != 0 || b.r != 0 || b.g != 0 || b.b != 0)
                n->reflect = 1;
        }
        if (rt_pigment_may_transmit(tx->pigment))
            n->transmit = 1;
    }
}

static void needs_object(const RgObject *o, Needs *n, int depth)
{
    if (!o || depth > 200)
        return;
    needs_texture(o->tex, n);
    needs_texture(o->interior_tex, n);
    for (int i = 0; i < o->nkids; i++)
        needs_object(o->kids[i], n, depth + 1);
}

/* Whether rt_object_opaque holds for o and everything under it (too deep: assume not). */
static int object_all_opaque(const RgObject *o, int depth)
{
    if (!o)
        return 1;
    if (depth > 200 || !rt_object_opaque(o))
        return 0;
    for (int i = 0; i < o->nkids; i++)
        if (!object_all_opaque(o->kids[i], depth + 1))
            return 0;
    for (int i = 0; i < o->nclip; i++)
        if (!object_all_opaque(o->clip[i], depth + 1))
            return 0;
    for (int i = 0; i < o->nbound; i++)
        if (!object_all_opaque(o->bound[i], depth + 1))
            return 0;
    return 1;
}

static void left_out_add(char *buf, size_t cap, const char *what)
{
    size_t len = strlen(buf);
    if (len && len + 2 < cap) {
        strcat(buf, ", ");
        len += 2;
    }
    if (len + strlen(what) + 1 < cap)
        strcat(buf, what);
}

/* ---- threads over tiles ---------------------------------------------------------------------- */

typedef struct Job {
    const RtCtx *c;
    RtEncode enc;
    int srgb_fast;          /* enc is the plain sRGB rule: srgb (below) encodes (0.0031308, 1) */
    RtSrgbTable *srgb;
    float *out;
    int ntx, nty, ntiles;
    int next;               /* next tile to take (under lock) */
    int finished;
    int cancelled;
    pthread_mutex_t lock;
} Job;

/* One cache line at least per worker, aligned: a thread's counters (written per ray) must not
 * share a line with what its neighbour reads per ray (measured: 2 threads traced mesh1m 1.46x
 * faster than 1 with the workers packed, 1.8x aligned). */
typedef struct Worker {
    _Alignas(64) Job *job;
    RtThread t;
    pthread_t tid;
} Worker;

static void write_tile(Job *j, const RtTile *tl, const double *lin)
{
    const RtCtx *c = j->c;
    int w = tl->x1 - tl->x0;
    /* neighbouring pixels often hold the very same values (background, flat areas): remember
     * the last encoding of each channel instead of calling pow again */
    double last_in[3] = {-1.0, -1.0, -1.0};
    float last_out[3] = {0, 0, 0};
    for (int y = tl->y0; y < tl->y1; y++)
        for (int x = tl->x0; x < tl->x1; x++) {
            const double *s = lin + 4 * ((y - tl->y0) * w + (x - tl->x0));
            float *d = j->out + 4 * ((size_t)y * c->width + x);
            double r = s[0], g = s[1], b = s[2], a = 1.0;
            if (c->opt->alpha) {
                a = 1.0 - d_min(1.0, d_max(0.0, s[3]));
                /* associated alpha inside, straight alpha in the file */
                if (a > 0.0) {
                    r /= a;
                    g /= a;
                    b /= a;
                }
            }
            double v[3] = {r, g, b};
            for (int k = 0; k < 3; k++) {
                if (v[k] != last_in[k]) {
                    last_in[k] = v[k];
                    last_out[k] = j->srgb_fast && v[k] > 0.0031308 && v[k] < 1.0
                                      ? rt_srgb_float(j->srgb, v[k])
                                      : (float)rt_encode(&j->enc, v[k]);
                }
                d[k] = last_out[k];
            }
            d[3] = (float)a;
        }
}

static void *worker_main(void *arg)
{
    Worker *wk = arg;
    Job *j = wk->job;
    const RtCtx *c = j->c;
    double lin[RT_TILE * RT_TILE * 4];
    for (;;) {
        pthread_mutex_lock(&j->lock);
        int k = -1;
        if (!j->cancelled && c->opt->cancel && *c->opt->cancel)
            j->cancelled = 1;
        if (!j->cancelled && j->next < j->ntiles)
            k = j->next++;
        pthread_mutex_unlock(&j->lock);
        if (k < 0)
            break;
        RtTile tl;
        tl.x0 = (k % j->ntx) * RT_TILE;
        tl.y0 = (k / j->ntx) * RT_TILE;
        tl.x1 = tl.x0 + RT_TILE < c->width ? tl.x0 + RT_TILE : c->width;
        tl.y1 = tl.y0 + RT_TILE < c->height ? tl.y0 + RT_TILE : c->height;
        rt_aa_tile(&wk->t, &tl, lin);
        write_tile(j, &tl, lin);
        pthread_mutex_lock(&j->lock);
        j->finished++;
        if (c->opt->progress && !c->opt->quiet) {
            fprintf(stderr, "\rprt: rendering %d/%d tiles (%d%%)", j->finished, j->ntiles,
                    (int)(100.0 * j->finished / j->ntiles));
            fflush(stderr);
        }
        pthread_mutex_unlock(&j->lock);
    }
    return NULL;
}

/* Everything rt_render sets up before the tiles (declared in trace.h by its owner): the
 * context's rules, what the scene needs, the light precomputations, the accel, the camera's
 * interiors. st (may be NULL) gets left_out and build_seconds. Returns 0, or -1 (no size, no
 * memory). */
int rt_ctx_init(RtCtx *cp, const RgScene *scene, const RtOptions *opt, RtStats *st)
{
    RtCtx c;
    memset(&c, 0, sizeof c);
    c.scene = scene;
    c.opt = opt;
    *cp = c;
    if (opt->width <= 0 || opt->height <= 0)
        return -1;
    c.width = opt->width;
    c.height = opt->height;
    /* POV-Ray 3.7 treats a scene without #version as a pre-3.7 one (measured: 3.6 opacity and
     * no gamma unless assumed_gamma is given) */
    c.legacy = scene->globals.version < 3.7 - 1e-9 || scene->globals.version_missing;
    c.max_level = scene->globals.max_trace_level > 0 ? scene->globals.max_trace_level : 5;
    c.adc_bailout = scene->globals.adc_bailout;
    c.ambient_light = rgb_of(scene->globals.ambient_light);
    double work_gamma = (scene->globals.assumed_gamma_set && scene->globals.assumed_gamma > 0)
                      ? scene->globals.assumed_gamma : 1.0;
    c.aa_gamma = work_gamma / 2.5;
    RgColor wl = scene->globals.irid_wavelength;
    c.irid_wl = (wl.r > 0 || wl.g > 0 || wl.b > 0) ? rgb_of(wl) : rgb(0.70, 0.52, 0.48);
    c.noise_generator = scene->globals.noise_generator ? scene->globals.noise_generator : 2;

    /* decided once per render: which stages this scene can ever need */
    Needs nd = {0, 0};
    for (int i = 0; i < scene->nobjects; i++)
        needs_object(scene->objects[i], &nd, 0);
    int casting = 0;
    for (int i = 0; i < scene->nlights; i++)
        if (!scene->lights[i].shadowless)
            casting = 1;
    c.want_shadows = casting && scene->nobjects > 0;
    c.want_reflection = nd.reflect;
    c.all_opaque = 1;
    for (int i = 0; i < scene->nobjects && c.all_opaque; i++)
        c.all_opaque = object_all_opaque(scene->objects[i], 0);
    c.want_refraction = nd.transmit;
    if (st) {
        if (!c.want_shadows)
            left_out_add(st->left_out, sizeof st->left_out,
                         scene->nlights == 0 ? "shadow rays (no lights)" : "shadow rays (no light casts shadows)");
        if (!c.want_reflection)
            left_out_add(st->left_out, sizeof st->left_out, "reflection (no finish reflects)");
        if (!c.want_refraction)
            left_out_add(st->left_out, sizeof st->left_out, "refraction (no pigment filters or transmits)");
        if (!opt->antialias)
            left_out_add(st->left_out, sizeof st->left_out, "anti-aliasing (off)");
    }

    RtLightPre *lpre = calloc((size_t)(scene->nlights > 0 ? scene->nlights : 1), sizeof *lpre);
    if (!lpre)
        return -1;
    for (int i = 0; i < scene->nlights; i++)
        rt_light_pre(&scene->lights[i], &lpre[i]);
    c.lpre = lpre;

    double t0 = now_seconds();
    c.accel = rt_accel_build(scene);
    rt_trace_init_interiors(&c);
    c.focal = rt_focal_blur_new(&scene->camera);    /* H43: NULL without aperture */
    if (st)
        st->build_seconds = now_seconds() - t0;
    *cp = c;
    return 0;
}

/* Frees what rt_ctx_init allocated (the light precomputations and the accel). */
void rt_ctx_release(RtCtx *c)
{
    rt_accel_free((RtAccel *)c->accel);
    rt_focal_blur_free((RtFocalBlur *)c->focal);    /* H43 */
    c->focal = NULL;
    free((void *)c->lpre);
    c->accel = NULL;
    c->lpre = NULL;
}

int rt_render(const RgScene *scene, const RtOptions *opt, float *out, RtStats *stats)
{
    RtStats st;
    memset(&st, 0, sizeof st);
    RtCtx c;
    if (rt_ctx_init(&c, scene, opt, &st) != 0) {
        if (stats)
            *stats = st;
        return -1;
    }
    double t1 = now_seconds();

    Job j;
    memset(&j, 0, sizeof j);
    j.c = &c;
    rt_encode_setup(scene, opt, &j.enc);
    /* rt_encode's sRGB branch (no legacy pass-through, no assumed_gamma, no file_gamma) */
    if (!j.enc.none && j.enc.work_gamma == 1.0 && !(j.enc.file_gamma > 0.0)) {
        j.srgb = malloc(sizeof *j.srgb);
        if (j.srgb) {
            rt_srgb_init(j.srgb);
            j.srgb_fast = 1;
        }
    }
    j.out = out;
    j.ntx = (c.width + RT_TILE - 1) / RT_TILE;
    j.nty = (c.height + RT_TILE - 1) / RT_TILE;
    j.ntiles = j.ntx * j.nty;
    pthread_mutex_init(&j.lock, NULL);

    int nthreads = opt->threads;
    if (nthreads <= 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        nthreads = n > 0 ? (int)n : 1;
    }
    if (nthreads > j.ntiles)
        nthreads = j.ntiles;
    if (nthreads > 256)
        nthreads = 256;
    if (nthreads < 1)
        nthreads = 1;

    Worker *wk = aligned_alloc(_Alignof(Worker), (size_t)nthreads * sizeof *wk);
    if (wk) memset(wk, 0, (size_t)nthreads * sizeof *wk);
    if (!wk) {
        free(j.srgb);
        pthread_mutex_destroy(&j.lock);
        rt_ctx_release(&c);
        return -1;
    }
    int aas = rt_aa_buffer_size(opt);
    int started = 0;
    for (int i = 0; wk && i < nthreads; i++) {
        wk[i].job = &j;
        wk[i].t.c = &c;
        if (aas > 0) {
            wk[i].t.aasize = aas;
            wk[i].t.aabuf = malloc(sizeof(RtSample) * (size_t)aas * aas);
            wk[i].t.aaflag = malloc((size_t)aas * aas);
        }
    }
    {
        /* the calling thread works too; the others are helpers, with room for deep ray trees
         * (max_trace_level up to 256 recursions of a few kB each) */
        pthread_attr_t attr;
        pthread_attr_init(&attr);
        pthread_attr_setstacksize(&attr, (size_t)16 << 20);
        for (int i = 1; i < nthreads; i++)
            if (pthread_create(&wk[i].tid, &attr, worker_main, &wk[i]) == 0)
                started++;
            else
                wk[i].job = NULL;
        pthread_attr_destroy(&attr);
        worker_main(&wk[0]);
        for (int i = 1; i < nthreads; i++)
            if (wk[i].job)
                pthread_join(wk[i].tid, NULL);
    }
    double t2 = now_seconds();
    if (opt->progress && !opt->quiet)
        fputc('\n', stderr);

    for (int i = 0; wk && i < nthreads; i++) {
        RtThread *t = &wk[i].t;
        st.camera_rays += t->camera_rays;
        st.shadow_rays += t->shadow_rays;
        st.reflected_rays += t->reflected_rays;
        st.refracted_rays += t->refracted_rays;
        st.aa_samples += t->aa_samples;
        free(t->aabuf);
        free(t->aaflag);
    }
    st.threads_used = 1 + started;
    st.trace_seconds = t2 - t1;
    int cancelled = j.cancelled;
    free(wk);
    free(j.srgb);
    pthread_mutex_destroy(&j.lock);
    rt_ctx_release(&c);
    if (stats)
        *stats = st;
    return cancelled ? -1 : 0;
}
