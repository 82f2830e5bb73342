/* options.h — prt's command line: POV-Ray switches, INI settings and GNU long options, one struct. */
#ifndef PRT_CLI_OPTIONS_H
#define PRT_CLI_OPTIONS_H

#include <stdio.h>

typedef enum CliMode {
    CLI_RENDER = 0,
    CLI_COMPARE,        /* prt compare scene.pov ... */
    CLI_DUMP_TOKENS,
    CLI_DUMP_AST,
    CLI_DUMP_GRAPH,
    CLI_HELP,
    CLI_VERSION,
    CLI_TRACE_PIXEL     /* --trace-pixel X,Y: the ray tree of one pixel (run.c) */
} CliMode;

typedef struct CliStrList {
    char **v;
    int n, cap;
} CliStrList;

typedef struct CliOptions {
    CliMode mode;
    char *input;            /* +I, Input_File_Name or the bare scene argument */
    char *output;           /* +O, -o, Output_File_Name; NULL: the scene name + the type's extension */
    char out_type;          /* +F letter: 'N' png, 'T'/'C' tga, 'P' ppm, 'E' exr, 'H' hdr, 'J' jpg,
                             * 'B' bmp; 0 when not given (PNG, or the -o extension) */
    int output_to_file;     /* -F: no file written */
    int bits;               /* +FN16 etc.: accepted, 8 bits are written */
    int width, height;      /* 320 x 240 */
    int antialias;          /* +A / -A (off) */
    double aa_threshold;    /* 0.3 */
    int aa_method;          /* +AM1 / +AM2 */
    int aa_depth;           /* +R, 3 */
    int jitter;             /* +J / -J (on) */
    double jitter_amount;   /* 1.0 */
    double aa_gamma;        /* +AG, 2.5 (accepted) */
    int threads;            /* +WT / --threads; 0: one per core */
    int verbose;            /* +V */
    int quiet;              /* -q: no summary, no progress, no warnings */
    int stats;              /* --stats: the summary says what the tracer left out */
    int display;            /* +D / -D: accepted, ignored */
    int alpha;              /* +UA */
    int quality;            /* +Q, 9 (accepted) */
    double clock;           /* +K / Clock= */
    int clock_set;          /* +K / Clock= given: clock_on is 1 (one image) */
    int initial_frame, final_frame;     /* +KFI / +KFF, Initial_Frame= / Final_Frame= (1) */
    int initial_frame_set, final_frame_set; /* given: POV-Ray animates unless (0,0) or (1,1) */
    double initial_clock, final_clock;  /* +KI / +KF, Initial_Clock= / Final_Clock= (0, 1) */
    double subset_start, subset_end;    /* +SF / +EF, Subset_Start_Frame= ...; -1: not given */
    int frame_step;         /* Frame_Step= (1) */
    int cyclic;             /* +KC / Cyclic_Animation= */
    double start_row, end_row, start_col, end_col; /* as given (1-based pixels, or a fraction
                                                    * below 1); -1: not given */
    CliStrList include_dirs; /* +L, -I, Library_Path (in order, each once) */
    CliStrList declares;     /* Declare=Name=Value, "Name=Value" each */
    /* prt compare */
    char *diff_path;         /* --diff heat.png */
    char *keep_dir;          /* --keep DIR */
    char *povray;            /* --povray PATH ("povray") */
    double min_psnr;         /* --min-psnr, 35 */
    double max_off;          /* --max-off, 0.01 */
    int texture_filter;      /* --texture-filter=mipmap (1) | none (0, the default) */
    int trace_x, trace_y;    /* --trace-pixel X,Y (image pixel, from the top left) */
    int json;                /* --json: --trace-pixel prints JSON */
} CliOptions;

void cli_options_init(CliOptions *o);
void cli_options_free(CliOptions *o);

/* Parses argv[1..argc-1] into o (after cli_options_init). Returns 0, or 2 after printing one
 * "prt: ..." line on stderr (usage error). */
int cli_parse_args(CliOptions *o, int argc, char **argv);

/* One POV-Ray switch such as "+W640" or "-A". `where` prefixes messages (an INI file position
 * "x.ini:3: " or ""). Returns 0, or 2 after printing the error. */
int cli_apply_switch(CliOptions *o, const char *arg, const char *where);
/* One INI-style setting Key=Value (keys are case-insensitive). `text` is quoted in messages. */
int cli_apply_setting(CliOptions *o, const char *key, const char *value, const char *text,
                      const char *where);

/* ini.c: reads a POV-Ray .ini file into o. Returns 0, or 2 after printing the error. */
int cli_read_ini(CliOptions *o, const char *path, int depth);

/* The output file the render writes (malloc'd): the scene's base name (or the given -o/+O)
 * with the output type's extension, as POV-Ray names it. */
char *cli_output_path(const CliOptions *o);
/* File-name extension (no dot) for an output type letter. */
const char *cli_type_ext(char type);
/* The output type letter for a file name's extension, 0 when it is not an image extension. */
char cli_ext_type(const char *path);
/* The scene file name to open: input as given, or with ".pov" added when only that exists. */
char *cli_scene_path(const char *input);

void cli_strlist_add(CliStrList *l, const char *s);
void cli_strlist_free(CliStrList *l);

/* POV-Ray's standard include directory, searched after +L/-I and $POVINC. */
#define CLI_STD_INCLUDE "/usr/share/povray-3.7/include"
/* Sets src's include path: dirs in order, then $POVINC (':'-separated), then CLI_STD_INCLUDE
 * (run.c). */
struct SrcSet;
void cli_setup_includes(struct SrcSet *src, const CliStrList *dirs);

/* run.c: the render pipeline and the --dump modes; return the exit status (0, 1 or 2). */
int cli_run_render(const CliOptions *o);
int cli_run_dump(const CliOptions *o);
/* run.c: prt --trace-pixel X,Y [--json] scene.pov: evaluates the scene and prints the ray tree
 * of that pixel's centre sample (render/raytree.h). */
int cli_run_trace_pixel(const CliOptions *o);
/* The RtOptions of a render with o's settings (size, anti-aliasing, threads, alpha, texture
 * filter; cancel, progress and file gamma are the caller's). */
struct RtOptions;
void cli_render_options(const CliOptions *o, struct RtOptions *ro);
/* run.c: the warnings about a finished scene (render/scene_check.h) through diag. */
struct RgScene;
struct Diag;
void cli_check_scene(const struct RgScene *s, struct Diag *diag);
/* compare.c: prt compare; self is the path of the prt program to run for prt's render. */
int cli_run_compare(const CliOptions *o, const char *self);

/* anim.c: POV-Ray's animation. The plan says which frames to render (on = 0: one image, whose
 * clock is +K's) and how to name their files; cli_anim_eval_options fills the evaluator's
 * clock words for one frame with POV-Ray's values and precision. */
typedef struct CliAnim {
    int on;                     /* an animation (Initial_Frame/Final_Frame given, not (0,0) or (1,1)) */
    int initial_frame, final_frame;   /* after POV-Ray's clamps (+1 when cyclic) */
    int start, end, step;       /* the frames rendered: start, start + step, ... <= end */
    double initial_clock, final_clock, delta;
    int digits;                 /* output names: frame numbers zero-padded to this width */
    int final_before_initial;   /* Final_Frame < Initial_Frame was given (then clamped) */
} CliAnim;
struct EvOptions;
void cli_anim_plan(const CliOptions *o, CliAnim *a);
int cli_anim_frames(const CliAnim *a);       /* how many frames the plan renders */
void cli_anim_eval_options(const CliOptions *o, const CliAnim *a, int frame,
                           struct EvOptions *eo);
char *cli_anim_output(const char *path, int frame, int digits);  /* scene.png -> scene07.png */
void cli_anim_warn(const CliOptions *o, const CliAnim *a);       /* clamped or 1-frame ranges */

/* help.c */
void cli_print_help(FILE *out);
void cli_print_version(FILE *out);

#endif
