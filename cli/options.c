/* options.c — parsing prt's command line: POV-Ray +/- switches, Key=Value settings, GNU long options. */
#include "cli/options.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- small helpers ----------------------------------------------------------------------- */

static char *xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = malloc(n);
    if (!p) {
        fputs("prt: out of memory\n", stderr);
        exit(1);
    }
    memcpy(p, s, n);
    return p;
}

static void set_str(char **dst, const char *s)
{
    free(*dst);
    *dst = xstrdup(s);
}

void cli_strlist_add(CliStrList *l, const char *s)
{
    if (l->n == l->cap) {
        int cap = l->cap ? l->cap * 2 : 8;
        char **v = realloc(l->v, (size_t)cap * sizeof *v);
        if (!v) {
            fputs("prt: out of memory\n", stderr);
            exit(1);
        }
        l->v = v;
        l->cap = cap;
    }
    l->v[l->n++] = xstrdup(s);
}

void cli_strlist_free(CliStrList *l)
{
    for (int i = 0; i < l->n; i++)
        free(l->v[i]);
    free(l->v);
    l->v = NULL;
    l->n = l->cap = 0;
}

static void add_include_dir(CliOptions *o, const char *dir)
{
    for (int i = 0; i < o->include_dirs.n; i++)
        if (!strcmp(o->include_dirs.v[i], dir))
            return; /* "If you specify the exact same path twice it is only counted once." */
    cli_strlist_add(&o->include_dirs, dir);
}

static int usage(const char *where, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static int usage(const char *where, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "prt: %s", where ? where : "");
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    return 2;
}

/* An option's text value (a file name, a program), which must not be empty: what it needs
 * ("a file name") and the option's name are for the message. */
static int set_text(char **dst, const char *v, const char *what, const char *name,
                    const char *where)
{
    if (!*v)
        return usage(where, "option '%s' needs %s", name, what);
    set_str(dst, v);
    return 0;
}

/* +L, -I: one more include directory. */
static int add_dir_option(CliOptions *o, const char *dir, const char *name, const char *where)
{
    if (!*dir)
        return usage(where, "option '%s' needs a directory", name);
    add_include_dir(o, dir);
    return 0;
}

static const char *skip_blanks(const char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    return s;
}

/* Whole-string numbers; leading/trailing blanks allowed (INI values), nothing else. */
static int parse_double(const char *s, double *out)
{
    char *end;
    s = skip_blanks(s);
    if (!*s)
        return -1;
    errno = 0;
    double v = strtod(s, &end);
    if (*skip_blanks(end) || errno == ERANGE || !isfinite(v))
        return -1;
    *out = v;
    return 0;
}

static int parse_int(const char *s, int *out)
{
    char *end;
    s = skip_blanks(s);
    if (!*s)
        return -1;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (*skip_blanks(end) || errno == ERANGE || v < -1000000000L || v > 1000000000L)
        return -1;
    *out = (int)v;
    return 0;
}

/* POV-Ray booleans: true/yes/on/1 are on, anything else is off. */
static int parse_bool(const char *s)
{
    s = skip_blanks(s);
    size_t n = strlen(s);
    while (n && (s[n - 1] == ' ' || s[n - 1] == '\t'))
        n--;
    return (n == 4 && !strncasecmp(s, "true", 4)) || (n == 3 && !strncasecmp(s, "yes", 3)) ||
           (n == 2 && !strncasecmp(s, "on", 2)) || (n == 1 && s[0] == '1');
}

void cli_options_init(CliOptions *o)
{
    memset(o, 0, sizeof *o);
    o->mode = CLI_RENDER;
    o->output_to_file = 1;
    o->bits = 8;
    o->width = 320;
    o->height = 240;
    o->aa_threshold = 0.3;
    o->aa_method = 1;
    o->aa_depth = 3;
    o->jitter = 1;
    o->jitter_amount = 1.0;
    o->aa_gamma = 2.5;
    o->quality = 9;
    o->initial_frame = o->final_frame = 1;
    o->final_clock = 1.0;
    o->subset_start = o->subset_end = -1;
    o->frame_step = 1;
    o->start_row = o->end_row = o->start_col = o->end_col = -1;
    o->min_psnr = 35.0;
    o->max_off = 0.01;
}

void cli_options_free(CliOptions *o)
{
    free(o->input);
    free(o->output);
    free(o->diff_path);
    free(o->keep_dir);
    free(o->povray);
    cli_strlist_free(&o->include_dirs);
    cli_strlist_free(&o->declares);
    memset(o, 0, sizeof *o);
}

/* ---- output types and names --------------------------------------------------------------- */

const char *cli_type_ext(char type)
{
    switch (type) {
    case 'T': case 'C': case 'S': return "tga";
    case 'P': return "ppm";
    case 'E': return "exr";
    case 'H': return "hdr";
    case 'J': return "jpg";
    case 'B': return "bmp";
    case 'I': return "tif";  /* internal: TIFF chosen by -o x.tif (no POV-Ray letter) */
    default: return "png";
    }
}

static const char *base_name(const char *path)
{
    const char *s = strrchr(path, '/');
    return s ? s + 1 : path;
}

char cli_ext_type(const char *path)
{
    static const struct { const char *ext; char type; } map[] = {
        {"png", 'N'}, {"tga", 'T'}, {"ppm", 'P'}, {"pnm", 'P'}, {"exr", 'E'}, {"hdr", 'H'},
        {"jpg", 'J'}, {"jpeg", 'J'}, {"bmp", 'B'}, {"tif", 'I'}, {"tiff", 'I'},
    };
    const char *dot = strrchr(base_name(path), '.');
    if (!dot)
        return 0;
    for (size_t i = 0; i < sizeof map / sizeof *map; i++)
        if (!strcasecmp(dot + 1, map[i].ext))
            return map[i].type;
    return 0;
}

static int same_type(char a, char b)
{
    if (a == 'C' || a == 'S') a = 'T';
    if (b == 'C' || b == 'S') b = 'T';
    return a == b;
}

static char *cat3(const char *a, const char *b, const char *c)
{
    size_t na = strlen(a), nb = strlen(b), nc = strlen(c);
    char *p = malloc(na + nb + nc + 1);
    if (!p) {
        fputs("prt: out of memory\n", stderr);
        exit(1);
    }
    memcpy(p, a, na);
    memcpy(p + na, b, nb);
    memcpy(p + na + nb, c, nc + 1);
    return p;
}

/* The scene name: the input with directory and extension removed ("object" without input). */
static char *scene_name(const CliOptions *o)
{
    const char *b = base_name(o->input ? o->input : "object.pov");
    const char *dot = strrchr(b, '.');
    size_t n = dot && dot != b ? (size_t)(dot - b) : strlen(b);
    char *s = malloc(n + 1);
    if (!s) {
        fputs("prt: out of memory\n", stderr);
        exit(1);
    }
    memcpy(s, b, n);
    s[n] = '\0';
    return s;
}

char *cli_output_path(const CliOptions *o)
{
    const char *out = o->output;
    char type = o->out_type;
    char *name = scene_name(o);
    char *r;
    struct stat st;
    if (!out || !*out) {
        r = cat3(name, ".", cli_type_ext(type));
    } else if (out[strlen(out) - 1] == '/' || (stat(out, &st) == 0 && S_ISDIR(st.st_mode))) {
        /* a directory: the default name inside it */
        char *dir = cat3(out, out[strlen(out) - 1] == '/' ? "" : "/", name);
        r = cat3(dir, ".", cli_type_ext(type));
        free(dir);
    } else {
        char t = cli_ext_type(out);
        if (t && (!type || same_type(t, type)))
            r = xstrdup(out);           /* the extension chooses the format */
        else
            r = cat3(out, ".", cli_type_ext(type)); /* POV-Ray appends the type's extension */
    }
    free(name);
    return r;
}

char *cli_scene_path(const char *input)
{
    if (access(input, F_OK) == 0)
        return xstrdup(input);
    if (!strchr(base_name(input), '.')) {
        char *p = cat3(input, ".pov", "");
        if (access(p, F_OK) == 0)
            return p;
        free(p);
    }
    return xstrdup(input);
}

/* ---- numeric values ------------------------------------------------------------------------ */

/* The numeric options: +switches, INI settings and long options name these directly. */
typedef enum NumId {
    N_WIDTH, N_HEIGHT, N_AA_THRESH, N_AA_METHOD, N_AA_GAMMA, N_AA_DEPTH, N_JITTER_AMOUNT,
    N_THREADS, N_QUALITY, N_CLOCK, N_INIT_FRAME, N_FINAL_FRAME, N_INIT_CLOCK, N_FINAL_CLOCK,
    N_SUBSET_START, N_SUBSET_END, N_FRAME_STEP,
    N_SR, N_ER, N_SC, N_EC, N_BITS,
    N_LONG_THREADS,     /* --threads also takes 0 (one per core) */
    N_MIN_PSNR, N_MAX_OFF,
    N_COUNT
} NumId;

typedef struct NumSpec {
    size_t off;         /* of the int or double field in CliOptions */
    int is_int;
    double lo, hi;      /* the values accepted */
} NumSpec;

#define INT_FIELD(f, lo, hi) {offsetof(CliOptions, f), 1, lo, hi}
#define DBL_FIELD(f, lo, hi) {offsetof(CliOptions, f), 0, lo, hi}

static const NumSpec nums[N_COUNT] = {
    [N_WIDTH] = INT_FIELD(width, 1, 65536),
    [N_HEIGHT] = INT_FIELD(height, 1, 65536),
    [N_AA_THRESH] = DBL_FIELD(aa_threshold, 0.0, 3.0),
    [N_AA_METHOD] = INT_FIELD(aa_method, 1, 2),
    [N_AA_GAMMA] = DBL_FIELD(aa_gamma, 0.01, 100.0),
    [N_AA_DEPTH] = INT_FIELD(aa_depth, 1, 9),
    [N_JITTER_AMOUNT] = DBL_FIELD(jitter_amount, 0.0, 1.0),
    [N_THREADS] = INT_FIELD(threads, 1, 1024),
    [N_QUALITY] = INT_FIELD(quality, 0, 11),
    [N_CLOCK] = DBL_FIELD(clock, -1e300, 1e300),
    [N_INIT_FRAME] = INT_FIELD(initial_frame, -1000000000, 1000000000),
    [N_FINAL_FRAME] = INT_FIELD(final_frame, -1000000000, 1000000000),
    [N_INIT_CLOCK] = DBL_FIELD(initial_clock, -1e300, 1e300),
    [N_FINAL_CLOCK] = DBL_FIELD(final_clock, -1e300, 1e300),
    [N_SUBSET_START] = DBL_FIELD(subset_start, 0.0, 1e9),
    [N_SUBSET_END] = DBL_FIELD(subset_end, 0.0, 1e9),
    [N_FRAME_STEP] = INT_FIELD(frame_step, -1000000000, 1000000000),
    [N_SR] = DBL_FIELD(start_row, 0.0, 1e9),
    [N_ER] = DBL_FIELD(end_row, 0.0, 1e9),
    [N_SC] = DBL_FIELD(start_col, 0.0, 1e9),
    [N_EC] = DBL_FIELD(end_col, 0.0, 1e9),
    [N_BITS] = INT_FIELD(bits, 5, 16),
    [N_LONG_THREADS] = INT_FIELD(threads, 0, 1024),
    [N_MIN_PSNR] = DBL_FIELD(min_psnr, -1e9, 1e9),
    [N_MAX_OFF] = DBL_FIELD(max_off, 0.0, 1.0),
};

/* How messages name the option a number was given to. */
typedef enum NameStyle {
    IN_SWITCH,          /* "bad number in option '+W6x'" */
    IN_SETTING,         /* "bad number in 'Width=6x'" */
    IN_LONG             /* "bad number '6x' for option '--width'" */
} NameStyle;

static const char *const style_phrase[] = {"in option ", "in ", "for option "};

/* Stores the number v in option id, checking its range; name is the switch, the setting's
 * text or the long option, quoted in messages. */
static int set_num(CliOptions *o, NumId id, const char *v, NameStyle style, const char *name,
                   const char *where)
{
    const NumSpec *s = &nums[id];
    const char *in = style_phrase[style];
    char *field = (char *)o + s->off;
    int ix = 0;
    double dx = 0.0;
    if (s->is_int ? parse_int(v, &ix) != 0 : parse_double(v, &dx) != 0) {
        if (style == IN_LONG)
            return usage(where, "bad number '%s' for option '%s'", v, name);
        return usage(where, "bad number %s'%s'", in, name);
    }
    if (s->is_int) {
        if (ix < s->lo || ix > s->hi)
            return usage(where, "value out of range %s'%s' (%d to %d)", in, name, (int)s->lo,
                         (int)s->hi);
        memcpy(field, &ix, sizeof ix);
    } else {
        if (dx < s->lo || dx > s->hi)
            return usage(where, "value out of range %s'%s' (%g to %g)", in, name, s->lo, s->hi);
        memcpy(field, &dx, sizeof dx);
    }
    if (id == N_CLOCK)          /* the animation words tell a given value from the default */
        o->clock_set = 1;
    else if (id == N_INIT_FRAME)
        o->initial_frame_set = 1;
    else if (id == N_FINAL_FRAME)
        o->final_frame_set = 1;
    return 0;
}

/* ---- POV-Ray switches ----------------------------------------------------------------------- */

/* What a switch does when it is not one of the NumId numbers. */
typedef enum SwKind {
    SW_AA = N_COUNT,    /* +A[threshold] */
    SW_JITTER,          /* +J[amount] */
    SW_LIBPATH, SW_INPUT, SW_OUTPUT, SW_DISPLAY, SW_VERBOSE, SW_FILETYPE, SW_ALPHA,
    SW_IGNORE,          /* accepted with anything after it, ignored */
    SW_IGNORE_NUM,      /* accepted with an optional number, ignored */
    SW_HEADER,          /* +HI: accepted with a warning */
    SW_CYCLIC,          /* +KC / -KC: cyclic animation */
    SW_HELP
} SwKind;

typedef struct SwDef {
    const char *name;
    int kind;           /* a NumId (+W640 sets the number) or a SwKind */
} SwDef;

/* Longest name wins, so "AM" beats "A" and "HI" beats "H". */
static const SwDef switches[] = {
    {"W", N_WIDTH}, {"H", N_HEIGHT}, {"A", SW_AA}, {"AM", N_AA_METHOD}, {"AG", N_AA_GAMMA},
    {"R", N_AA_DEPTH}, {"J", SW_JITTER}, {"L", SW_LIBPATH}, {"I", SW_INPUT}, {"O", SW_OUTPUT},
    {"D", SW_DISPLAY}, {"V", SW_VERBOSE}, {"F", SW_FILETYPE}, {"WT", N_THREADS},
    {"UA", SW_ALPHA}, {"Q", N_QUALITY}, {"K", N_CLOCK}, {"KFI", N_INIT_FRAME},
    {"KFF", N_FINAL_FRAME}, {"KI", N_INIT_CLOCK}, {"KF", N_FINAL_CLOCK}, {"SR", N_SR},
    {"ER", N_ER}, {"SC", N_SC}, {"EC", N_EC}, {"HI", SW_HEADER}, {"?", SW_HELP},
    /* accepted and ignored: streams, bounding, display, animation and radiosity details */
    {"GA", SW_IGNORE}, {"GD", SW_IGNORE}, {"GF", SW_IGNORE}, {"GR", SW_IGNORE}, {"GS", SW_IGNORE},
    {"GW", SW_IGNORE}, {"GP", SW_IGNORE}, {"GI", SW_IGNORE}, {"TH", SW_IGNORE},
    {"RVP", SW_IGNORE}, {"RF", SW_IGNORE}, {"HR", SW_IGNORE}, {"MV", SW_IGNORE_NUM},
    {"MB", SW_IGNORE_NUM}, {"MI", SW_IGNORE_NUM}, {"WL", SW_IGNORE_NUM}, {"X", SW_IGNORE_NUM},
    {"P", SW_IGNORE_NUM}, {"C", SW_IGNORE_NUM}, {"B", SW_IGNORE_NUM}, {"KC", SW_CYCLIC},
    {"UD", SW_IGNORE_NUM}, {"UF", SW_IGNORE_NUM}, {"UO", SW_IGNORE_NUM}, {"UL", SW_IGNORE_NUM},
    {"UV", SW_IGNORE_NUM}, {"UR", SW_IGNORE_NUM}, {"SU", SW_IGNORE_NUM}, {"SF", N_SUBSET_START},
    {"EF", N_SUBSET_END}, {"SP", SW_IGNORE_NUM}, {"EP", SW_IGNORE_NUM}, {"STP", N_FRAME_STEP},
};

static const SwDef *find_switch(const char *body)
{
    const SwDef *best = NULL;
    size_t bestn = 0;
    for (size_t i = 0; i < sizeof switches / sizeof *switches; i++) {
        size_t n = strlen(switches[i].name);
        if (n > bestn && !strncasecmp(body, switches[i].name, n)) {
            best = &switches[i];
            bestn = n;
        }
    }
    return best;
}

static int file_type(CliOptions *o, const char *arg, const char *v, int on, const char *where)
{
    static const char letters[] = "NTCPEHJBS";
    char t = (char)toupper((unsigned char)v[0]);
    if (!strchr(letters, t) || !t)
        return usage(where, "unknown output file type '%c' in option '%s'", v[0], arg);
    o->out_type = t;
    o->output_to_file = on;
    if (v[1])
        return set_num(o, N_BITS, v + 1, IN_SWITCH, arg, where);
    return 0;
}

int cli_apply_switch(CliOptions *o, const char *arg, const char *where)
{
    int on = arg[0] == '+';
    const char *body = arg + 1;
    const SwDef *d = find_switch(body);
    if (!d || !*body)
        return usage(where, "unknown option '%s'", arg);
    const char *v = body + strlen(d->name);
    if (d->kind < N_COUNT)
        return set_num(o, (NumId)d->kind, v, IN_SWITCH, arg, where);
    switch ((SwKind)d->kind) {
    case SW_AA:
        o->antialias = on;
        return *v ? set_num(o, N_AA_THRESH, v, IN_SWITCH, arg, where) : 0;
    case SW_JITTER:
        o->jitter = on;
        return *v ? set_num(o, N_JITTER_AMOUNT, v, IN_SWITCH, arg, where) : 0;
    case SW_LIBPATH: return add_dir_option(o, v, arg, where);
    case SW_INPUT: return set_text(&o->input, v, "a file name", arg, where);
    case SW_OUTPUT: return set_text(&o->output, v, "a file name", arg, where);
    case SW_DISPLAY:
        o->display = on;
        return 0;
    case SW_VERBOSE:
        if (*v)
            return usage(where, "unknown option '%s'", arg);
        o->verbose = on;
        return 0;
    case SW_FILETYPE:
        if (!*v) {
            o->output_to_file = on;
            return 0;
        }
        return file_type(o, arg, v, on, where);
    case SW_ALPHA:
        if (*v)
            return usage(where, "unknown option '%s'", arg);
        o->alpha = on;
        return 0;
    case SW_HEADER:
        fprintf(stderr, "prt: warning: %soption '%s' (include header) is not supported, ignored\n",
                where ? where : "", arg);
        return 0;
    case SW_HELP:
        o->mode = CLI_HELP;
        return 0;
    case SW_CYCLIC:
        if (*v)
            return usage(where, "unknown option '%s'", arg);
        o->cyclic = on;
        return 0;
    case SW_IGNORE:
        return 0;
    case SW_IGNORE_NUM: {
        double x;
        if (*v && parse_double(v, &x) != 0)
            return usage(where, "bad number in option '%s'", arg);
        return 0;
    }
    }
    return usage(where, "unknown option '%s'", arg);
}

/* ---- INI-style settings ---------------------------------------------------------------------- */

/* What a setting does when it is not one of the NumId numbers. */
typedef enum SetKind {
    ST_INPUT = N_COUNT, ST_OUTPUT, ST_AA, ST_JITTER, ST_LIBPATH, ST_DECLARE, ST_DISPLAY,
    ST_VERBOSE, ST_FILETYPE, ST_ALPHA, ST_TO_FILE, ST_HEADER, ST_CYCLIC, ST_IGNORE
} SetKind;

/* kind: a NumId (Width=640 sets the number) or a SetKind */
static const struct { const char *key; int kind; } settings[] = {
    {"Input_File_Name", ST_INPUT}, {"Output_File_Name", ST_OUTPUT}, {"Width", N_WIDTH},
    {"Height", N_HEIGHT}, {"Antialias", ST_AA}, {"Antialias_Threshold", N_AA_THRESH},
    {"Antialias_Depth", N_AA_DEPTH}, {"Sampling_Method", N_AA_METHOD},
    {"Antialias_Gamma", N_AA_GAMMA}, {"Jitter", ST_JITTER}, {"Jitter_Amount", N_JITTER_AMOUNT},
    {"Library_Path", ST_LIBPATH}, {"Declare", ST_DECLARE}, {"Display", ST_DISPLAY},
    {"Verbose", ST_VERBOSE}, {"Work_Threads", N_THREADS}, {"Output_File_Type", ST_FILETYPE},
    {"Output_Alpha", ST_ALPHA}, {"Quality", N_QUALITY}, {"Clock", N_CLOCK},
    {"Initial_Frame", N_INIT_FRAME}, {"Final_Frame", N_FINAL_FRAME},
    {"Initial_Clock", N_INIT_CLOCK}, {"Final_Clock", N_FINAL_CLOCK}, {"Start_Row", N_SR},
    {"End_Row", N_ER}, {"Start_Column", N_SC}, {"End_Column", N_EC},
    {"Output_to_File", ST_TO_FILE}, {"Bits_Per_Color", N_BITS}, {"Include_Header", ST_HEADER},
    /* POV-Ray settings accepted and ignored */
    {"Pause_When_Done", ST_IGNORE}, {"Video_Mode", ST_IGNORE}, {"Palette", ST_IGNORE},
    {"Display_Gamma", ST_IGNORE}, {"File_Gamma", ST_IGNORE}, {"Test_Abort", ST_IGNORE},
    {"Test_Abort_Count", ST_IGNORE}, {"Continue_Trace", ST_IGNORE}, {"Create_Ini", ST_IGNORE},
    {"Buffer_Output", ST_IGNORE}, {"Buffer_Size", ST_IGNORE}, {"Dither", ST_IGNORE},
    {"Dither_Method", ST_IGNORE}, {"Bounding", ST_IGNORE}, {"Bounding_Threshold", ST_IGNORE},
    {"Bounding_Method", ST_IGNORE}, {"Light_Buffer", ST_IGNORE}, {"Vista_Buffer", ST_IGNORE},
    {"Remove_Bounds", ST_IGNORE}, {"Split_Unions", ST_IGNORE},
    {"Max_Image_Buffer_Memory", ST_IGNORE}, {"Debug_Console", ST_IGNORE},
    {"Fatal_Console", ST_IGNORE}, {"Render_Console", ST_IGNORE},
    {"Statistic_Console", ST_IGNORE}, {"Warning_Console", ST_IGNORE},
    {"All_Console", ST_IGNORE}, {"Debug_File", ST_IGNORE}, {"Fatal_File", ST_IGNORE},
    {"Render_File", ST_IGNORE}, {"Statistic_File", ST_IGNORE}, {"Warning_File", ST_IGNORE},
    {"All_File", ST_IGNORE}, {"Warning_Level", ST_IGNORE}, {"Version", ST_IGNORE},
    {"Cyclic_Animation", ST_CYCLIC}, {"Field_Render", ST_IGNORE}, {"Odd_Field", ST_IGNORE},
    {"Subset_Start_Frame", N_SUBSET_START}, {"Subset_End_Frame", N_SUBSET_END},
    {"Frame_Step", N_FRAME_STEP}, {"Pre_Scene_Command", ST_IGNORE},
    {"Pre_Frame_Command", ST_IGNORE}, {"Post_Scene_Command", ST_IGNORE},
    {"Post_Frame_Command", ST_IGNORE}, {"User_Abort_Command", ST_IGNORE},
    {"Fatal_Error_Command", ST_IGNORE}, {"Pre_Scene_Return", ST_IGNORE},
    {"Pre_Frame_Return", ST_IGNORE}, {"Post_Scene_Return", ST_IGNORE},
    {"Post_Frame_Return", ST_IGNORE}, {"User_Abort_Return", ST_IGNORE},
    {"Fatal_Error_Return", ST_IGNORE}, {"Render_Block_Size", ST_IGNORE},
    {"Render_Pattern", ST_IGNORE}, {"Render_Block_Step", ST_IGNORE},
    {"Preview_Start_Size", ST_IGNORE}, {"Preview_End_Size", ST_IGNORE},
    {"Draw_Vistas", ST_IGNORE}, {"High_Reproducibility", ST_IGNORE},
    {"Radiosity_File_Name", ST_IGNORE}, {"Radiosity_From_File", ST_IGNORE},
    {"Radiosity_To_File", ST_IGNORE}, {"Radiosity_Vain_Pretrace", ST_IGNORE},
    {"Compression", ST_IGNORE}, {"Grayscale_Output", ST_IGNORE}, {"Histogram_Type", ST_IGNORE},
    {"Histogram_Name", ST_IGNORE}, {"Histogram_Grid_Size", ST_IGNORE},
    {"Clockless_Animation", ST_IGNORE}, {"Real_Time_Raytracing", ST_IGNORE},
    {"Output_File_Gamma", ST_IGNORE}, {"Use_Read_Stdin", ST_IGNORE},
};

int cli_apply_setting(CliOptions *o, const char *key, const char *value, const char *text,
                      const char *where)
{
    int kind = -1;
    for (size_t i = 0; i < sizeof settings / sizeof *settings; i++)
        if (!strcasecmp(key, settings[i].key)) {
            kind = settings[i].kind;
            break;
        }
    if (kind < 0)
        return usage(where, "unknown option '%s'", key);
    if (kind < N_COUNT)
        return set_num(o, (NumId)kind, value, IN_SETTING, text, where);
    switch ((SetKind)kind) {
    case ST_INPUT:
    case ST_OUTPUT:
    case ST_LIBPATH:
        if (!*value)
            return usage(where, "'%s' needs a value", text);
        if (kind == ST_INPUT)
            set_str(&o->input, value);
        else if (kind == ST_OUTPUT)
            set_str(&o->output, value);
        else
            add_include_dir(o, value);
        return 0;
    case ST_AA: o->antialias = parse_bool(value); return 0;
    case ST_JITTER: o->jitter = parse_bool(value); return 0;
    case ST_DECLARE: {
        const char *eq = strchr(value, '=');
        if (!eq || eq == value || !eq[1])
            return usage(where, "bad declaration '%s' (expected Declare=Name=Value)", text);
        cli_strlist_add(&o->declares, value);
        return 0;
    }
    case ST_DISPLAY: o->display = parse_bool(value); return 0;
    case ST_VERBOSE: o->verbose = parse_bool(value); return 0;
    case ST_FILETYPE: {
        static const char letters[] = "NTCPEHJBS";
        char t = (char)toupper((unsigned char)value[0]);
        if (!t || value[1] || !strchr(letters, t))
            return usage(where, "unknown output file type in '%s'", text);
        o->out_type = t;
        return 0;
    }
    case ST_ALPHA: o->alpha = parse_bool(value); return 0;
    case ST_TO_FILE: o->output_to_file = parse_bool(value); return 0;
    case ST_CYCLIC: o->cyclic = parse_bool(value); return 0;
    case ST_HEADER:
        fprintf(stderr, "prt: warning: %s'%s' (include header) is not supported, ignored\n",
                where ? where : "", text);
        return 0;
    case ST_IGNORE:
        return 0;
    }
    return usage(where, "unknown option '%s'", key);
}

/* "Key=Value" given on the command line. */
static int apply_setting_text(CliOptions *o, const char *text, const char *where)
{
    const char *eq = strchr(text, '=');
    size_t kn = (size_t)(eq - text);
    char key[128];
    while (kn && (text[kn - 1] == ' ' || text[kn - 1] == '\t'))
        kn--;
    if (kn == 0 || kn >= sizeof key)
        return usage(where, "unknown option '%s'", text);
    memcpy(key, text, kn);
    key[kn] = '\0';
    return cli_apply_setting(o, key, skip_blanks(eq + 1), text, where);
}

/* ---- the command line ------------------------------------------------------------------------- */

typedef enum LongKind {
    LO_OUTPUT, LO_WIDTH, LO_HEIGHT, LO_THREADS, LO_QUIET, LO_HELP, LO_VERSION, LO_DUMP_TOKENS,
    LO_DUMP_AST, LO_DUMP_GRAPH, LO_STATS, LO_INCLUDE, LO_VERBOSE,
    LO_DIFF, LO_MIN_PSNR, LO_MAX_OFF, LO_KEEP, LO_POVRAY, LO_TEXTURE_FILTER, LO_TRACE_PIXEL,
    LO_JSON
} LongKind;

static const struct { const char *name; char shortopt; LongKind kind; int has_arg, compare; } longs[] = {
    {"output", 'o', LO_OUTPUT, 1, 0},
    {"width", 'W', LO_WIDTH, 1, 0},
    {"height", 'H', LO_HEIGHT, 1, 0},
    {"threads", 0, LO_THREADS, 1, 0},
    {"quiet", 'q', LO_QUIET, 0, 0},
    {"help", 'h', LO_HELP, 0, 0},
    {"version", 0, LO_VERSION, 0, 0},
    {"dump-tokens", 0, LO_DUMP_TOKENS, 0, 0},
    {"dump-ast", 0, LO_DUMP_AST, 0, 0},
    {"dump-graph", 0, LO_DUMP_GRAPH, 0, 0},
    {"stats", 0, LO_STATS, 0, 0},
    {"include-dir", 'I', LO_INCLUDE, 1, 0},
    {"verbose", 0, LO_VERBOSE, 0, 0},
    {"diff", 0, LO_DIFF, 1, 1},
    {"min-psnr", 0, LO_MIN_PSNR, 1, 1},
    {"max-off", 0, LO_MAX_OFF, 1, 1},
    {"keep", 0, LO_KEEP, 1, 1},
    {"povray", 0, LO_POVRAY, 1, 1},
    {"texture-filter", 0, LO_TEXTURE_FILTER, 1, 0},
    {"trace-pixel", 0, LO_TRACE_PIXEL, 1, 0},
    {"json", 0, LO_JSON, 0, 0},
};

/* --trace-pixel X,Y: two whole numbers from 0 (checked against the image size later). */
static int parse_pixel(CliOptions *o, const char *opt, const char *val)
{
    char *end;
    errno = 0;
    long x = strtol(val, &end, 10);
    if (end == val || (*end != ',' && *end != 'x') || x < 0 || x > 1000000 || errno)
        return usage(NULL, "bad pixel '%s' for option '%s' (expected X,Y, e.g. 160,120)", val, opt);
    const char *p = end + 1;
    long y = strtol(p, &end, 10);
    if (end == p || *end || y < 0 || y > 1000000 || errno)
        return usage(NULL, "bad pixel '%s' for option '%s' (expected X,Y, e.g. 160,120)", val, opt);
    o->trace_x = (int)x;
    o->trace_y = (int)y;
    return 0;
}

static int set_mode(CliOptions *o, CliMode m, const char *opt)
{
    if (o->mode == CLI_COMPARE)
        return usage(NULL, "option '%s' cannot be used with 'prt compare'", opt);
    if (o->mode != CLI_RENDER && o->mode != CLI_HELP && o->mode != CLI_VERSION && o->mode != m)
        return usage(NULL, "option '%s' cannot be combined with another --dump option", opt);
    if (o->mode != CLI_HELP && o->mode != CLI_VERSION)
        o->mode = m;
    return 0;
}

static int apply_long(CliOptions *o, int k, const char *opt, const char *val)
{
    switch ((LongKind)k) {
    case LO_OUTPUT: return set_text(&o->output, val, "a file name", opt, NULL);
    case LO_WIDTH: return set_num(o, N_WIDTH, val, IN_LONG, opt, NULL);
    case LO_HEIGHT: return set_num(o, N_HEIGHT, val, IN_LONG, opt, NULL);
    case LO_THREADS: return set_num(o, N_LONG_THREADS, val, IN_LONG, opt, NULL);
    case LO_QUIET: o->quiet = 1; return 0;
    case LO_HELP: o->mode = CLI_HELP; return 0;
    case LO_VERSION: if (o->mode != CLI_HELP) o->mode = CLI_VERSION; return 0;
    case LO_DUMP_TOKENS: return set_mode(o, CLI_DUMP_TOKENS, opt);
    case LO_DUMP_AST: return set_mode(o, CLI_DUMP_AST, opt);
    case LO_DUMP_GRAPH: return set_mode(o, CLI_DUMP_GRAPH, opt);
    case LO_STATS: o->stats = 1; return 0;
    case LO_VERBOSE: o->verbose = 1; return 0;
    case LO_INCLUDE: return add_dir_option(o, val, opt, NULL);
    case LO_DIFF: return set_text(&o->diff_path, val, "a file name", opt, NULL);
    case LO_KEEP: return set_text(&o->keep_dir, val, "a directory", opt, NULL);
    case LO_POVRAY: return set_text(&o->povray, val, "a program", opt, NULL);
    case LO_MIN_PSNR: return set_num(o, N_MIN_PSNR, val, IN_LONG, opt, NULL);
    case LO_MAX_OFF: return set_num(o, N_MAX_OFF, val, IN_LONG, opt, NULL);
    case LO_TEXTURE_FILTER:
        if (!strcmp(val, "mipmap"))
            o->texture_filter = 1;
        else if (!strcmp(val, "none"))
            o->texture_filter = 0;
        else
            return usage(NULL, "bad value '%s' for option '%s' (mipmap or none)", val, opt);
        return 0;
    case LO_TRACE_PIXEL:
        if (set_mode(o, CLI_TRACE_PIXEL, opt) != 0)
            return 2;
        return parse_pixel(o, opt, val);
    case LO_JSON: o->json = 1; return 0;
    }
    return usage(NULL, "unknown option '%s'", opt);
}

static int has_ext(const char *s, const char *ext)
{
    size_t n = strlen(s), e = strlen(ext);
    return n > e && !strcasecmp(s + n - e, ext);
}

static int set_input(CliOptions *o, const char *arg)
{
    if (o->input && strcmp(o->input, arg))
        return usage(NULL, "more than one scene file: '%s' and '%s'", o->input, arg);
    set_str(&o->input, arg);
    return 0;
}

/* A bare argument: an .ini file, an INI file named without extension, or the scene. */
static int bare_arg(CliOptions *o, const char *arg)
{
    if (has_ext(arg, ".ini"))
        return cli_read_ini(o, arg, 0);
    if (!strchr(base_name(arg), '.') && access(arg, F_OK) != 0) {
        char *ini = cat3(arg, ".ini", "");
        int is_ini = access(ini, F_OK) == 0;
        int rc = is_ini ? cli_read_ini(o, ini, 0) : 0;
        free(ini);
        if (is_ini)
            return rc;
    }
    return set_input(o, arg);
}

int cli_parse_args(CliOptions *o, int argc, char **argv)
{
    int i = 1, rc = 0;
    int only_opts = 0;
    if (argc > 1 && !strcmp(argv[1], "compare")) {
        o->mode = CLI_COMPARE;
        i = 2;
    }
    /* POV-Ray: "+H" or "-?" alone on the command line is the help switch. */
    if (argc == 2 && (!strcasecmp(argv[1], "+h") || !strcasecmp(argv[1], "-?") ||
                      !strcasecmp(argv[1], "+?"))) {
        o->mode = CLI_HELP;
        return 0;
    }
    for (; i < argc && rc == 0; i++) {
        const char *a = argv[i];
        if (only_opts) {
            rc = bare_arg(o, a);
        } else if (!strcmp(a, "--")) {
            only_opts = 1;
        } else if (a[0] == '-' && a[1] == '-') {
            const char *name = a + 2;
            const char *eq = strchr(name, '=');
            size_t n = eq ? (size_t)(eq - name) : strlen(name);
            int k = -1;
            for (size_t j = 0; j < sizeof longs / sizeof *longs; j++)
                if (strlen(longs[j].name) == n && !strncmp(name, longs[j].name, n)) {
                    k = (int)j;
                    break;
                }
            char opt[64];
            snprintf(opt, sizeof opt, "--%.*s", (int)(n < 40 ? n : 40), name);
            if (k < 0)
                return usage(NULL, "unknown option '%s'", a);
            if (longs[k].compare && o->mode != CLI_COMPARE)
                return usage(NULL, "option '%s' is only for 'prt compare'", opt);
            const char *val = NULL;
            if (longs[k].has_arg) {
                if (eq)
                    val = eq + 1;
                else if (i + 1 < argc)
                    val = argv[++i];
                else
                    return usage(NULL, "option '%s' needs a value", opt);
            } else if (eq) {
                return usage(NULL, "option '%s' takes no value", opt);
            }
            rc = apply_long(o, (int)longs[k].kind, opt, val);
        } else if (a[0] == '-' && a[1] && !a[2] && strchr("oWHqhI", a[1])) {
            /* GNU short options: -o FILE, -W N, -H N, -I DIR, -q, -h */
            int k = -1;
            for (size_t j = 0; j < sizeof longs / sizeof *longs; j++)
                if (longs[j].shortopt == a[1])
                    k = (int)j;
            const char *val = NULL;
            if (longs[k].has_arg) {
                if (i + 1 >= argc)
                    return usage(NULL, "option '%s' needs a value", a);
                val = argv[++i];
            }
            rc = apply_long(o, (int)longs[k].kind, a, val);
        } else if ((a[0] == '+' || a[0] == '-') && a[1]) {
            rc = cli_apply_switch(o, a, NULL);
        } else if (a[0] != '+' && a[0] != '-' && strchr(a, '=') && access(a, F_OK) != 0) {
            rc = apply_setting_text(o, a, NULL);
        } else if (a[0] == '+' || a[0] == '-') {
            return usage(NULL, "unknown option '%s'", a);
        } else {
            rc = bare_arg(o, a);
        }
    }
    if (rc)
        return rc;
    if (o->mode == CLI_HELP || o->mode == CLI_VERSION)
        return 0;
    if (o->json && o->mode != CLI_TRACE_PIXEL)
        return usage(NULL, "option '--json' is only for --trace-pixel");
    if (!o->input)
        return usage(NULL, "no scene file given (try 'prt --help')");
    return 0;
}
