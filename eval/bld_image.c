/* bld_image.c — builders for image_map, image_pattern, bump_map and material_map blocks: file spec, POV-Ray 3.7's gamma rules, palettes, map options. */
#include "eval/bld.h"
#include "render/image_map.h"
#include "render/img.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* File types as POV-Ray 3.7 names them (the keyword before the file name). */
enum { FT_NONE, FT_PNG, FT_JPEG, FT_TGA, FT_PPM, FT_PGM, FT_TIFF, FT_HDR, FT_EXR, FT_GIF,
       FT_IFF, FT_SYS, FT_BMP };

static const struct { int kw; int ft; const char *ext; } file_types[] = {
    {K_png, FT_PNG, "png"}, {K_jpeg, FT_JPEG, "jpg"}, {K_tga, FT_TGA, "tga"},
    {K_ppm, FT_PPM, "ppm"}, {K_pgm, FT_PGM, "pgm"}, {K_tiff, FT_TIFF, "tif"},
    {K_hdr, FT_HDR, "hdr"}, {K_exr, FT_EXR, "exr"}, {K_gif, FT_GIF, "gif"},
    {K_iff, FT_IFF, "iff"}, {K_sys, FT_SYS, "png"}, {K_bmp, FT_BMP, "bmp"},
};

#define FILE_TYPE_LIST "png, jpeg, tga, ppm, pgm, tiff, hdr, exr, gif, iff, bmp or sys"

static int ft_of_kw(int kw)
{
    for (size_t i = 0; i < sizeof file_types / sizeof file_types[0]; i++)
        if (file_types[i].kw == kw)
            return file_types[i].ft;
    return FT_NONE;
}

static int ft_of_ext(const char *name)
{
    const char *dot = strrchr(name, '.');
    const char *slash = strrchr(name, '/');
    if (!dot || (slash && dot < slash))
        return -1;                       /* no extension */
    static const struct { const char *e; int ft; } ex[] = {
        {"png", FT_PNG}, {"jpg", FT_JPEG}, {"jpeg", FT_JPEG}, {"tga", FT_TGA}, {"ppm", FT_PPM},
        {"pgm", FT_PGM}, {"tif", FT_TIFF}, {"tiff", FT_TIFF}, {"hdr", FT_HDR}, {"exr", FT_EXR},
        {"gif", FT_GIF}, {"iff", FT_IFF}, {"bmp", FT_BMP},
    };
    for (size_t i = 0; i < sizeof ex / sizeof ex[0]; i++)
        if (strcasecmp(dot + 1, ex[i].e) == 0)
            return ex[i].ft;
    return FT_NONE;
}

/* ---- gamma (POV-Ray 3.7's Parse_Image and the format readers) -------------------------- */

typedef struct Curve { int kind; double g; } Curve;    /* kind 0 neutral, 1 power (decode x^g), 2 sRGB */

static double curve_decode(Curve c, double x)
{
    switch (c.kind) {
    case 1: return x > 0.0 ? pow(x, c.g) : 0.0;
    case 2: return x <= 0.04045 ? x / 12.92 : pow((x + 0.055) / 1.055, 2.4);
    default: return x;
    }
}

/* What the reader does: correct = 0 leaves values as stored; else decode with `file` and
 * encode for the working gamma (x^(1/work), 1 = linear). */
typedef struct Decode { int correct; Curve file; double work; } Decode;

static double decode(const Decode *d, double x)
{
    if (!d->correct)
        return x;
    double v = curve_decode(d->file, x);
    if (d->work != 1.0 && v > 0.0)
        v = pow(v, 1.0 / d->work);
    return v;
}

/* What the PNG header says (chunks before the image data). */
typedef struct PngInfo {
    int ok, ctype, depth, srgb, has_gama;
    double gama;                /* the file's encoding gamma (gAMA / 100000) */
    int npal;
    unsigned char pal[256][4];  /* rgb + alpha from tRNS */
} PngInfo;

static uint32_t be32(const unsigned char *p) { return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]; }

static void png_info(FILE *f, PngInfo *pi)
{
    memset(pi, 0, sizeof *pi);
    unsigned char sig[8], h[8];
    if (fread(sig, 1, 8, f) != 8 || memcmp(sig, "\x89PNG\r\n\x1a\n", 8) != 0)
        return;
    while (fread(h, 1, 8, f) == 8) {
        uint32_t len = be32(h);
        if (len > (1u << 24))
            return;
        if (memcmp(h + 4, "IDAT", 4) == 0 || memcmp(h + 4, "IEND", 4) == 0)
            break;
        unsigned char *d = malloc(len + 1);
        if (!d || fread(d, 1, len, f) != len) { free(d); return; }
        if (memcmp(h + 4, "IHDR", 4) == 0 && len >= 13) {
            pi->ok = 1;
            pi->depth = d[8];
            pi->ctype = d[9];
        } else if (memcmp(h + 4, "PLTE", 4) == 0) {
            pi->npal = (int)(len / 3 > 256 ? 256 : len / 3);
            for (int i = 0; i < pi->npal; i++) {
                memcpy(pi->pal[i], d + 3 * i, 3);
                pi->pal[i][3] = 255;
            }
        } else if (memcmp(h + 4, "tRNS", 4) == 0 && pi->ctype == 3) {
            for (uint32_t i = 0; i < len && i < 256; i++)
                pi->pal[i][3] = d[i];
        } else if (memcmp(h + 4, "gAMA", 4) == 0 && len >= 4) {
            pi->has_gama = 1;
            pi->gama = be32(d) / 100000.0;
        } else if (memcmp(h + 4, "sRGB", 4) == 0) {
            pi->srgb = 1;
        }
        free(d);
        if (fseek(f, 4, SEEK_CUR) != 0)     /* CRC */
            return;
    }
}

/* GIF: the colour table of the first image (local, else global) and its transparent index. */
static void gif_info(FILE *f, PngInfo *pi)
{
    memset(pi, 0, sizeof *pi);
    unsigned char h[13];
    if (fread(h, 1, 13, f) != 13 || memcmp(h, "GIF", 3) != 0)
        return;
    pi->ok = 1;
    int trans = -1;
    if (h[10] & 0x80) {
        pi->npal = 1 << ((h[10] & 7) + 1);
        for (int i = 0; i < pi->npal; i++) {
            if (fread(pi->pal[i], 1, 3, f) != 3) return;
            pi->pal[i][3] = 255;
        }
    }
    int c;
    while ((c = fgetc(f)) != EOF) {
        if (c == 0x21) {                    /* extension: graphic control holds transparency */
            int label = fgetc(f), n;
            while ((n = fgetc(f)) > 0) {
                unsigned char b[256];
                if (fread(b, 1, (size_t)n, f) != (size_t)n) return;
                if (label == 0xF9 && n >= 4 && (b[0] & 1))
                    trans = b[3];
            }
        } else if (c == 0x2C) {
            unsigned char d[9];
            if (fread(d, 1, 9, f) != 9) return;
            if (d[8] & 0x80) {
                pi->npal = 1 << ((d[8] & 7) + 1);
                for (int i = 0; i < pi->npal; i++) {
                    if (fread(pi->pal[i], 1, 3, f) != 3) return;
                    pi->pal[i][3] = 255;
                }
            }
            break;
        } else {
            break;
        }
    }
    if (trans >= 0 && trans < pi->npal)
        pi->pal[trans][3] = 0;
}

/* The scene's gamma handling when the image is read (POV's sceneData->gammaMode). */
enum { GM_NONE, GM_36, GM_37 };

static int gamma_mode(Ev *ev, double *work)
{
    const RgGlobals *g = &ev->scene->globals;
    int legacy = g->version < 3.7 - 1e-9 || g->version_missing;
    *work = (g->assumed_gamma_set && g->assumed_gamma > 0) ? g->assumed_gamma : 1.0;
    if (g->assumed_gamma_set)
        return legacy ? GM_36 : GM_37;
    return legacy ? GM_NONE : GM_37;
}

/* ---- reading the block's file spec ------------------------------------------------------ */

typedef struct Spec {
    int ft;
    const char *name;           /* as written */
    Span at;                    /* the file name */
    int gamma_given;
    Curve gamma;
    int premul_given, premul;
} Spec;

static void read_spec(Ev *ev, EvCursor *c, const Ast *block, Spec *s)
{
    memset(s, 0, sizeof *s);
    const Ast *it = ev_next(ev, c);
    if (!it)
        ev_error(ev, block->span, "%s needs an image file: a file type (" FILE_TYPE_LIST
                 ") and a file name", kw_name(block->op));
    if (it->kind == A_FUNCTION)
        ev_error(ev, it->span, "function images in %s are not supported yet", kw_name(block->op));
    if (it->kind == A_KW && it->op == K_function)
        ev_error(ev, it->span, "function images in %s are not supported yet", kw_name(block->op));
    if (it->kind == A_KW) {
        s->ft = ft_of_kw(it->op);
        if (s->ft == FT_NONE)
            ev_error(ev, it->span, "expected an image file type (" FILE_TYPE_LIST
                     ") or a file name, not '%s'", kw_name(it->op));
        if (it->op == K_sys)
            s->ft = FT_PNG;                 /* the system format is PNG on Unix */
        it = ev_next(ev, c);
        if (!it || !ev_is_expr(it))
            ev_error(ev, it ? it->span : c->block, "expected the image file name (a string)");
        s->at = it->span;
        s->name = ev_string(ev, it);
    } else if (it->kind == A_IDENT && !ev_lookup(ev, it->str)) {
        ev_error(ev, it->span, "unknown image file type '%s' (expected " FILE_TYPE_LIST ")",
                 it->str);
    } else if (ev_is_expr(it)) {
        s->at = it->span;
        s->name = ev_string(ev, it);
        int ft = ft_of_ext(s->name);
        if (ft == -1)
            ft = FT_PNG;                    /* no extension: POV's default output type */
        if (ft == FT_NONE)
            ev_error(ev, it->span, "cannot tell the image file type from the name \"%s\"; "
                     "give it before the name (" FILE_TYPE_LIST ")", s->name);
        s->ft = ft;
    } else {
        ev_error(ev, it->span, "expected an image file type (" FILE_TYPE_LIST ") and a file name");
    }
    /* gamma / premultiplied directly after the file name */
    for (;;) {
        const Ast *n = ev_peek(ev, c);
        if (!n || n->kind != A_KW)
            break;
        if (n->op == K_gamma) {
            ev_next(ev, c);
            const Ast *g = ev_peek(ev, c);
            s->gamma_given = 1;
            if (g && g->kind == A_KW && g->op == K_srgb) {
                ev_next(ev, c);
                s->gamma.kind = 2;
            } else {
                double v = ev_next_float(ev, c);
                if (v <= 0.0)
                    ev_error(ev, c->last, "gamma value must be positive");
                s->gamma.kind = v == 1.0 ? 0 : 1;
                s->gamma.g = v;
            }
        } else if (n->op == K_premultiplied) {
            ev_next(ev, c);
            s->premul_given = 1;
            s->premul = (int)ev_next_float(ev, c) != 0;
        } else {
            break;
        }
    }
}

/* Finds the file: as written (POV-Ray looks in the current directory first), beside the file
 * the block is in, on the include path; each also with the type's extension appended. */
static char *find_image(Ev *ev, const Spec *s)
{
    const SrcFile *from = s->at.file != SRC_NONE ? src_get(ev->src, s->at.file) : NULL;
    const char *ext = "png";
    for (size_t i = 0; i < sizeof file_types / sizeof file_types[0]; i++)
        if (file_types[i].ft == s->ft) { ext = file_types[i].ext; break; }
    for (int pass = 0; pass < 2; pass++) {
        char name[4096];
        snprintf(name, sizeof name, pass ? "%s.%s" : "%s", s->name, ext);
        if (access(name, R_OK) == 0)
            return strdup(name);
        char *p = src_find(ev->src, name, from ? from->path : NULL);
        if (p)
            return p;
    }
    return NULL;
}

/* The images a scene has read, decoded (BldState.images): a list in the arena. */
typedef struct ImgCache {
    struct ImgCache *next;
    const char *path;
    Decode d;
    int gamma_correct, ft;
    int w, h, has_alpha, npal;
    const float *pix;
    const uint8_t *index;
    const RgColor *pal;
} ImgCache;

/* Reads and decodes the image into m (pixels, palette, alpha) by POV-Ray 3.7's rules. */
static void load_image(Ev *ev, const Spec *s, int gamma_correct, RtImageMap *m)
{
    char *path = find_image(ev, s);
    if (!path)
        ev_error(ev, s->at, "cannot find image file \"%s\"", s->name);
    PngInfo pi;
    memset(&pi, 0, sizeof pi);
    FILE *f = fopen(path, "rb");
    if (!f) {
        free(path);
        ev_error(ev, s->at, "cannot read image file \"%s\"", s->name);
    }
    if (s->ft == FT_PNG) {
        png_info(f, &pi);
        if (!pi.ok) {
            fclose(f);
            free(path);
            ev_error(ev, s->at, "cannot read image file \"%s\": not a PNG file", s->name);
        }
    } else if (s->ft == FT_GIF) {
        gif_info(f, &pi);
    }
    fclose(f);
    m->path = strcpy(bld_alloc(ev, strlen(path) + 1), path);

    /* the decoding POV-Ray applies */
    double work;
    int mode = gamma_mode(ev, &work);
    Decode d = {0, {0, 0}, 1.0};
    int have_default = 0;
    Curve def = {0, 0};
    if (s->gamma_given) {
        d.correct = 1;
        def = s->gamma;
        have_default = 1;
        d.work = gamma_correct && mode != GM_NONE ? work : 1.0;
    } else if (gamma_correct && mode != GM_NONE) {
        d.correct = 1;
        d.work = work;
        if (mode == GM_36) {
            have_default = 1;
            def.kind = work == 1.0 ? 0 : 1;
            def.g = work;
        }
    }
    if (d.correct) {
        Curve srgb = {2, 0};
        switch (s->ft) {
        case FT_PNG:
            if (s->gamma_given) d.file = def;
            else if (pi.srgb) d.file = srgb;
            else if (pi.has_gama && pi.gama > 0) { d.file.kind = 1; d.file.g = 1.0 / pi.gama; }
            else d.file = have_default ? def : srgb;
            break;
        case FT_PPM: case FT_PGM: case FT_TIFF:
            if (have_default) d.file = def;
            else d.correct = 0;             /* POV-Ray: PPM/PGM/TIFF only with a default gamma (measured) */
            break;
        case FT_HDR: case FT_EXR:
            if (s->gamma_given) d.file = def;
            else d.file.kind = 0;           /* linear files */
            break;
        default:
            d.file = have_default ? def : srgb;
            break;
        }
    }
    if (d.correct && d.file.kind == 0 && d.work == 1.0)
        d.correct = 0;

    /* one read per file and decoding per scene */
    for (const ImgCache *e = ev->bld->images; e; e = e->next)
        if (strcmp(e->path, path) == 0 && e->d.correct == d.correct && e->d.work == d.work &&
            e->d.file.kind == d.file.kind && e->d.file.g == d.file.g && e->gamma_correct == gamma_correct &&
            e->ft == s->ft) {
            free(path);
            m->path = e->path;
            m->w = e->w;
            m->h = e->h;
            m->width = e->w;
            m->height = e->h;
            m->pix = e->pix;
            m->has_alpha = e->has_alpha;
            m->index = e->index;
            m->pal = e->pal;
            m->npal = e->npal;
            m->premul = s->premul_given ? s->premul : s->ft == FT_EXR;
            return;
        }
    ImgBuf img;
    char err[512];
    if (img_read(path, &img, err, sizeof err) != 0) {
        /* the module's message names the file again ("cannot read 'PATH': why"): keep the why */
        const char *why = err;
        size_t pl = strlen(path);
        if (strncmp(why, "cannot read '", 13) == 0 && strncmp(why + 13, path, pl) == 0 &&
            strncmp(why + 13 + pl, "': ", 3) == 0)
            why += 16 + pl;
        free(path);
        ev_error(ev, s->at, "cannot read image file \"%s\": %s", s->name, why);
    }

    int w = img.width, h = img.height, nch = img.channels;
    m->w = w;
    m->h = h;
    m->width = w;
    m->height = h;
    m->has_alpha = nch == 2 || nch == 4;
    m->premul = s->premul_given ? s->premul : s->ft == FT_EXR;
    size_t npx = (size_t)w * (size_t)h;
    float *pix = bld_alloc(ev, npx * 4 * sizeof(float));
    /* 8-bit grey PNGs go through a 256-entry table and are stored back as 8-bit integers
     * (truncated): measured, rgb 32 comes out as sRGB 28. */
    int quant = s->ft == FT_PNG && pi.ctype == 0 && pi.depth <= 8;
    for (size_t k = 0; k < npx; k++) {
        const float *src = img.pix + k * (size_t)nch;
        float r, g, b, a = 1.0f;
        if (nch <= 2) {
            r = g = b = src[0];
            if (nch == 2) a = src[1];
        } else {
            r = src[0]; g = src[1]; b = src[2];
            if (nch == 4) a = src[3];
        }
        double dr = decode(&d, r), dg = decode(&d, g), db = decode(&d, b);
        if (quant) {
            /* the table entry's grey value in float, truncated to 8 bits (POV's Gray_Int8) */
            float fx = (float)dr;
            float fg = fx * 0.297f + fx * 0.589f;
            fg = fg + fx * 0.114f;
            float fv = fg * 255.0f;
            dr = (double)(int)fv / 255.0;
            dg = dr;
            db = dr;
        }
        pix[4 * k] = (float)dr;
        pix[4 * k + 1] = (float)dg;
        pix[4 * k + 2] = (float)db;
        pix[4 * k + 3] = a;
    }
    m->pix = pix;

    /* palette images: the index of every pixel from its colour (OpenImageIO gives colours) */
    if ((s->ft == FT_PNG && pi.ctype == 3 && pi.npal > 0) || (s->ft == FT_GIF && pi.npal > 0)) {
        uint8_t *idx = bld_alloc(ev, npx);
        RgColor *pal = bld_alloc(ev, (size_t)pi.npal * sizeof *pal);
        int any_alpha = 0;
        for (int i = 0; i < pi.npal; i++) {
            pal[i].r = decode(&d, pi.pal[i][0] / 255.0);
            pal[i].g = decode(&d, pi.pal[i][1] / 255.0);
            pal[i].b = decode(&d, pi.pal[i][2] / 255.0);
            pal[i].f = 0.0;
            pal[i].t = 1.0 - pi.pal[i][3] / 255.0;
            if (pi.pal[i][3] != 255) any_alpha = 1;
        }
        int bad = 0;
        for (size_t k = 0; k < npx && !bad; k++) {
            const float *src = img.pix + k * (size_t)nch;
            int r, g, b, a = 255;
            if (nch <= 2) { r = g = b = (int)lrintf(src[0] * 255.0f); if (nch == 2) a = (int)lrintf(src[1] * 255.0f); }
            else { r = (int)lrintf(src[0] * 255.0f); g = (int)lrintf(src[1] * 255.0f); b = (int)lrintf(src[2] * 255.0f);
                   if (nch == 4) a = (int)lrintf(src[3] * 255.0f); }
            int found = -1;
            for (int i = 0; i < pi.npal; i++)
                if (pi.pal[i][0] == r && pi.pal[i][1] == g && pi.pal[i][2] == b &&
                    (!m->has_alpha || pi.pal[i][3] == a)) { found = i; break; }
            if (found < 0) bad = 1;
            else idx[k] = (uint8_t)found;
        }
        if (!bad) {
            m->index = idx;
            m->pal = pal;
            m->npal = pi.npal;
            m->has_alpha = any_alpha;
        }
    }
    img_free(&img);
    ImgCache *e = bld_alloc(ev, sizeof *e);
    e->path = m->path;
    e->d = d;
    e->gamma_correct = gamma_correct;
    e->ft = s->ft;
    e->w = m->w;
    e->h = m->h;
    e->pix = m->pix;
    e->has_alpha = m->has_alpha;
    e->index = m->index;
    e->pal = m->pal;
    e->npal = m->npal;
    e->next = ev->bld->images;
    ev->bld->images = e;
    free(path);
}

static void map_init(RtImageMap *m)
{
    memset(m, 0, sizeof *m);
    m->gradient = v3(1, -1, 0);
    m->torus_r0 = 1.0;
    m->use = RT_IMG_USE_COLOR;
    atomic_init(&m->tex, NULL);
}

/* The options image_map, bump_map, image_pattern and material_map share. Returns 1 when
 * `it` was one of them. */
static int common_item(Ev *ev, EvCursor *c, const Ast *it, RtImageMap *m, int strict)
{
    if (it->kind != A_KW)
        return 0;
    switch (it->op) {
    case K_once:
        m->once = 1;
        return 1;
    case K_map_type: {
        double v = ev_next_float(ev, c);
        int t = (int)v;
        if (t != 0 && t != 1 && t != 2 && t != 5)
            ev_error(ev, c->last, "invalid map_type %g (image maps take 0 planar, 1 spherical, "
                     "2 cylindrical or 5 torus)", v);
        m->map_type = t;
        return 1;
    }
    case K_interpolate: {
        double v = ev_next_float(ev, c);
        int t = (int)v;
        if (strict && t != 2 && t != 3 && t != 4)
            ev_error(ev, c->last, "invalid interpolate %g (2 bilinear, 3 bicubic or 4 normalized "
                     "distance)", v);
        m->interp = (t == 2 || t == 3 || t == 4) ? t : RT_IMG_INTERP_NONE;
        return 1;
    }
    case K_repeat: {
        V3 r = ev_next_vector(ev, c);
        if (r.x <= 0.0 || r.y <= 0.0)
            ev_error(ev, c->last, "zero or negative image repeat vector");
        m->width = m->w * r.x;
        m->height = m->h * r.y;
        return 1;
    }
    case K_offset: {
        V3 o = ev_next_vector(ev, c);
        m->off_u = o.x * -(double)m->w;
        m->off_v = o.y * -(double)m->h;
        return 1;
    }
    default:
        return 0;
    }
}

/* filter/transmit N, F and filter/transmit all F (image_map only). */
static void filter_item(Ev *ev, EvCursor *c, const Ast *it, RtImageMap *m, RgColor **pal)
{
    int is_filter = it->op == K_filter || it->op == K_alpha;
    const char *what = is_filter ? "filter" : "transmit";
    const Ast *n = ev_peek(ev, c);
    if (n && n->kind == A_KW && n->op == K_all) {
        ev_next(ev, c);
        double v = ev_next_float(ev, c);
        if (is_filter) m->all_filter = v; else m->all_transmit = v;
        for (int i = 0; m->index && i < m->npal; i++) {
            if (is_filter) (*pal)[i].f = v; else (*pal)[i].t = v;
        }
        return;
    }
    double r = ev_next_float(ev, c);
    Span at = c->last;
    if (!m->index)
        ev_error(ev, it->span, "%s N, F needs a palette image (use %s all F for others)", what, what);
    int reg = (int)(r + 0.01);
    if (reg < 0 || reg >= m->npal)
        ev_error(ev, at, "%s colour index %d out of range (the palette has %d entries)", what, reg,
                 m->npal);
    double v = ev_next_float(ev, c);
    if (is_filter) (*pal)[reg].f = v; else (*pal)[reg].t = v;
}

/* A private, writable copy of the palette (filter/transmit change entries). */
static RgColor *own_palette(Ev *ev, RtImageMap *m)
{
    if (!m->index || m->npal <= 0)
        return NULL;
    RgColor *p = bld_alloc(ev, (size_t)m->npal * sizeof *p);
    memcpy(p, m->pal, (size_t)m->npal * sizeof *p);
    m->pal = p;
    return p;
}

static RtImageMap *new_map(Ev *ev, EvCursor *c, const Ast *block, int gamma_correct)
{
    RtImageMap *m = bld_alloc(ev, sizeof *m);
    map_init(m);
    ev_cursor_init(ev, c, block);
    Spec s;
    read_spec(ev, c, block, &s);
    load_image(ev, &s, gamma_correct, m);
    return m;
}

void bld_image_map_pigment(Ev *ev, const Ast *block, RgPigment *p)
{
    EvCursor c;
    RtImageMap *m = new_map(ev, &c, block, 1);
    RgColor *pal = own_palette(ev, m);
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (common_item(ev, &c, it, m, 1))
            continue;
        if (it->kind == A_KW && (it->op == K_use_color || it->op == K_use_colour)) {
            m->use = RT_IMG_USE_COLOR;
            continue;
        }
        if (it->kind == A_KW && it->op == K_use_index) {
            m->use = RT_IMG_USE_INDEX;
            continue;
        }
        if (it->kind == A_KW && (it->op == K_filter || it->op == K_transmit || it->op == K_alpha)) {
            if (it->op == K_alpha)
                ev_warning(ev, it->span, "keyword alpha discontinued; use filter instead");
            filter_item(ev, &c, it, m, &pal);
            continue;
        }
        bld_unexpected(ev, it, "image_map");
    }
    p->kind = RG_PIG_IMAGE;
    p->pattern = m;
}

void bld_image_pattern(Ev *ev, const Ast *block, RtPattern *pat)
{
    EvCursor c;
    RtImageMap *m = new_map(ev, &c, block, 0);     /* POV: no gamma unless `gamma` is given */
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (common_item(ev, &c, it, m, 0))
            continue;
        if (it->kind == A_KW && (it->op == K_use_color || it->op == K_use_colour)) {
            m->use = RT_IMG_USE_COLOR;
            continue;
        }
        if (it->kind == A_KW && it->op == K_use_index) {
            /* POV-Ray 3.7 tests `Use` for non-zero, and its USE_INDEX is non-zero: an
             * image_pattern takes the grey value even with use_index (measured) */
            m->use = RT_IMG_USE_COLOR;
            continue;
        }
        if (it->kind == A_KW && it->op == K_use_alpha) {
            m->use = RT_IMG_USE_ALPHA;
            continue;
        }
        bld_unexpected(ev, it, "image_pattern");
    }
    pat->kind = RT_PAT_IMAGE;
    pat->image = m;
    pat->frequency = 0.0;           /* POV: image patterns have no frequency unless given */
}

void bld_bump_map(Ev *ev, const Ast *block, RtNormalPattern *np)
{
    EvCursor c;
    RtImageMap *m = new_map(ev, &c, block, 0);
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (common_item(ev, &c, it, m, 0))
            continue;
        if (it->kind == A_KW && it->op == K_bump_size) {
            np->bump_size = ev_next_float(ev, &c);
            continue;
        }
        if (it->kind == A_KW && (it->op == K_use_color || it->op == K_use_colour)) {
            m->use = RT_IMG_USE_COLOR;
            continue;
        }
        if (it->kind == A_KW && it->op == K_use_index) {
            m->use = RT_IMG_USE_INDEX;
            continue;
        }
        bld_unexpected(ev, it, "bump_map");
    }
    np->pat.kind = RT_PAT_IMAGE;
    np->pat.image = m;
    np->pat.frequency = 0.0;
    np->bump_map = 1;
}

void bld_material_map(Ev *ev, const Ast *block, RgTexture *t)
{
    EvCursor c;
    RtImageMap *m = new_map(ev, &c, block, 0);
    m->use = RT_IMG_USE_INDEX;
    RgTexture **tex = NULL;
    int n = 0, cap = 0;
    const Ast *it;
    while ((it = ev_next(ev, &c))) {
        if (common_item(ev, &c, it, m, 0))
            continue;
        if (it->kind == A_BLOCK && it->op == K_texture) {
            if (n == cap) {
                cap = cap ? cap * 2 : 8;
                RgTexture **nt = bld_alloc(ev, (size_t)cap * sizeof *nt);
                if (n) memcpy(nt, tex, (size_t)n * sizeof *nt);
                tex = nt;
            }
            tex[n++] = bld_texture(ev, it);
            continue;
        }
        bld_unexpected(ev, it, "material_map");
    }
    if (n == 0)
        ev_error(ev, block->span, "material_map needs at least one texture");
    m->material_n = n;
    RtTextureMap *tm = bld_alloc(ev, sizeof *tm);
    memset(tm, 0, sizeof *tm);
    rt_pattern_init(&tm->pat, RT_PAT_IMAGE);
    tm->pat.image = m;
    tm->pat.frequency = 0.0;
    tm->pat.noise_generator = ev->scene->globals.noise_generator ? ev->scene->globals.noise_generator : 2;
    tm->pat.nwaves = ev->scene->globals.number_of_waves ? ev->scene->globals.number_of_waves : 10;
    double *val = bld_alloc(ev, (size_t)n * sizeof *val);
    for (int i = 0; i < n; i++)
        val[i] = i;
    tm->n = n;
    tm->value = val;
    tm->tex = (const RgTexture *const *)tex;
    t->tmap = tm;
}
