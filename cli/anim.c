/* anim.c — POV-Ray's animation options: the frame range to render and each frame's clock words. */
#include "cli/options.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eval/eval.h"

/* POV-Ray hands the scene these words as declarations printed with "%g": six significant
 * digits (a clock_delta of 1/3 is 0.333333 in the scene). */
static double as_declared(double v)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%g", v);
    return strtod(buf, NULL);
}

/* A +SF/+EF value: 0 or from 1 a frame number, between them a fraction of the frames. */
static int subset_frame(double v, int initial, int final)
{
    if (v < 0)
        v = 0;
    if (v == 0 || v >= 1)
        return (int)v;
    return (int)((double)(final - initial + 1) * v);
}

void cli_anim_plan(const CliOptions *o, CliAnim *a)
{
    memset(a, 0, sizeof *a);
    a->step = 1;
    /* POV-Ray animates unless the frames are (0, 0) or (1, 1), counting a frame not given as 0 */
    int fi = o->initial_frame_set ? o->initial_frame : 0;
    int ff = o->final_frame_set ? o->final_frame : 0;
    if ((fi == 0 && ff == 0) || (fi == 1 && ff == 1))
        return;
    a->on = 1;
    a->initial_frame = o->initial_frame_set ? o->initial_frame : 1;
    if (a->initial_frame < 0)
        a->initial_frame = 0;
    a->final_frame = o->final_frame_set ? o->final_frame : 1;
    a->final_before_initial = a->final_frame < a->initial_frame;
    if (a->final_before_initial)
        a->final_frame = a->initial_frame;
    a->initial_clock = o->initial_clock;
    a->final_clock = o->final_clock;
    a->step = o->frame_step > 1 ? o->frame_step : 1;
    if (o->cyclic)
        a->final_frame++;           /* the last frame would repeat the first */
    if (o->subset_start >= 0) {
        a->start = subset_frame(o->subset_start, a->initial_frame, a->final_frame);
        if (a->start < a->initial_frame)
            a->start = a->initial_frame;
    } else {
        a->start = a->initial_frame;
    }
    if (o->subset_end >= 0) {
        a->end = subset_frame(o->subset_end, a->initial_frame, a->final_frame);
        if (a->end < a->start)
            a->end = a->start;
    } else {
        a->end = o->cyclic ? a->final_frame - 1 : a->final_frame;
    }
    /* a single frame divides by zero: POV-Ray's clock is then not a number */
    a->delta = (a->final_clock - a->initial_clock) / (double)(a->final_frame - a->initial_frame);
    a->digits = 1;
    for (int f = a->final_frame; f >= 10; f /= 10)
        a->digits++;
}

int cli_anim_frames(const CliAnim *a)
{
    return a->on ? (a->end - a->start) / a->step + 1 : 1;
}

void cli_anim_eval_options(const CliOptions *o, const CliAnim *a, int frame, EvOptions *eo)
{
    if (!a->on) {
        /* one image: +K / Clock= sets clock (and clock_on); the other words are 0 */
        eo->clock = (double)(float)o->clock;
        eo->clock_on = o->clock_set;
        eo->frame_number = eo->initial_frame = eo->final_frame = 0;
        eo->initial_clock = eo->final_clock = eo->clock_delta = 0;
        return;
    }
    /* the clock reaches the scene in single precision, the other words through "%g" */
    eo->clock = (double)(float)(a->delta * (double)(frame - a->initial_frame) + a->initial_clock);
    eo->clock_on = 1;
    eo->frame_number = frame;
    eo->initial_frame = a->initial_frame;
    eo->final_frame = a->final_frame;
    eo->initial_clock = as_declared(a->initial_clock);
    eo->final_clock = as_declared(a->final_clock);
    eo->clock_delta = as_declared(a->delta);
}

char *cli_anim_output(const char *path, int frame, int digits)
{
    /* POV-Ray's names: the frame number, zero-padded, before the extension (scene07.png) */
    const char *slash = strrchr(path, '/');
    const char *dot = strrchr(slash ? slash + 1 : path, '.');
    size_t stem = dot ? (size_t)(dot - path) : strlen(path);
    size_t n = strlen(path) + 32;
    char *r = malloc(n);
    if (!r) {
        fputs("prt: out of memory\n", stderr);
        exit(1);
    }
    snprintf(r, n, "%.*s%0*d%s", (int)stem, path, digits, frame, dot ? dot : "");
    return r;
}

void cli_anim_warn(const CliOptions *o, const CliAnim *a)
{
    if (!a->on || o->quiet)
        return;
    if (a->final_before_initial)
        fprintf(stderr, "prt: warning: Final_Frame %d is before Initial_Frame %d; POV-Ray renders "
                "frame %d only\n", o->final_frame, a->initial_frame, a->initial_frame);
    if (a->final_frame == a->initial_frame)
        fprintf(stderr, "prt: warning: the animation has one frame (Initial_Frame = Final_Frame "
                "= %d): clock and clock_delta are not numbers, as in POV-Ray\n", a->initial_frame);
}
