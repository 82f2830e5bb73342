/* compare.c — prt compare: render a scene with POV-Ray and with prt, measure both, print the metrics. */
#include "cli/options.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "render/img.h"

#define CMP_THRESH 0.04

/* Set when compare is interrupted: both children get the signal too, then files are cleaned. */
static volatile sig_atomic_t cmp_interrupted;

static void on_signal(int sig)
{
    (void)sig;
    cmp_interrupted = 1;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static char *fmt(const char *f, ...) __attribute__((format(printf, 1, 2)));

static char *fmt(const char *f, ...)
{
    va_list ap;
    va_start(ap, f);
    int n = vsnprintf(NULL, 0, f, ap);
    va_end(ap);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (s) {
        va_start(ap, f);
        vsnprintf(s, (size_t)n + 1, f, ap);
        va_end(ap);
    }
    if (!s) {
        fputs("prt: out of memory\n", stderr);
        exit(2);
    }
    return s;
}

/* The render options both programs get, in POV-Ray's spelling. */
static void common_args(const CliOptions *o, CliStrList *l)
{
    char *s;
#define ADD(...) (s = fmt(__VA_ARGS__), cli_strlist_add(l, s), free(s))
    ADD("+W%d", o->width);
    ADD("+H%d", o->height);
    if (o->antialias) {
        ADD("+A%g", o->aa_threshold);
        ADD("+AM%d", o->aa_method);
        ADD("+R%d", o->aa_depth);
        if (o->jitter)
            ADD("+J%g", o->jitter_amount);
        else
            ADD("-J");
    } else {
        ADD("-A");
    }
    for (int i = 0; i < o->include_dirs.n; i++)
        ADD("+L%s", o->include_dirs.v[i]);
    for (int i = 0; i < o->declares.n; i++)
        ADD("Declare=%s", o->declares.v[i]);
    if (o->clock != 0)
        ADD("+K%.17g", o->clock);
    if (o->alpha)
        ADD("+UA");
    if (o->threads > 0)
        ADD("+WT%d", o->threads);
    if (o->start_row >= 0)
        ADD("+SR%.17g", o->start_row);
    if (o->end_row >= 0)
        ADD("+ER%.17g", o->end_row);
    if (o->start_col >= 0)
        ADD("+SC%.17g", o->start_col);
    if (o->end_col >= 0)
        ADD("+EC%.17g", o->end_col);
#undef ADD
}

/* Puts a NULL after the last entry (for execvp) without counting it. */
static void null_terminate(CliStrList *l)
{
    cli_strlist_add(l, "");
    free(l->v[--l->n]);
    l->v[l->n] = NULL;
}

/* Runs argv with stdout and stderr into log; returns the wait status, or -1. */
static int run_child(char **argv, const char *log, double *seconds)
{
    double t0 = now();
    pid_t pid = fork();
    if (pid < 0) {
        fprintf(stderr, "prt: cannot start '%s': %s\n", argv[0], strerror(errno));
        return -1;
    }
    if (pid == 0) {
        int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int in = open("/dev/null", O_RDONLY);
        if (fd >= 0) {
            dup2(fd, STDOUT_FILENO);
            dup2(fd, STDERR_FILENO);
            close(fd);
        }
        if (in >= 0) {
            dup2(in, STDIN_FILENO);
            close(in);
        }
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        execvp(argv[0], argv);
        fprintf(stderr, "cannot run '%s': %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            status = -1;
            break;
        }
    }
    *seconds = now() - t0;
    return status;
}

static void print_log(const char *who, const char *log)
{
    FILE *f = fopen(log, "r");
    if (!f)
        return;
    char buf[4096];
    size_t n;
    fprintf(stderr, "---- %s output ----\n", who);
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        fwrite(buf, 1, n, stderr);
    fclose(f);
    fprintf(stderr, "---- end of %s output ----\n", who);
}

/* True when the render worked; otherwise prints why with the program's output. */
static int render_ok(const char *who, int status, const char *log, const char *image)
{
    struct stat st;
    if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0 && stat(image, &st) == 0)
        return 1;
    if (status == -1)
        fprintf(stderr, "prt: %s failed\n", who);
    else if (WIFSIGNALED(status))
        fprintf(stderr, "prt: %s failed (killed by signal %d)\n", who, WTERMSIG(status));
    else if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
        fprintf(stderr, "prt: %s failed (exit status %d)\n", who, WEXITSTATUS(status));
    else
        fprintf(stderr, "prt: %s wrote no image\n", who);
    print_log(who, log);
    return 0;
}

static char *dir_of(const char *path)
{
    const char *s = strrchr(path, '/');
    if (!s)
        return fmt(".");
    if (s == path)
        return fmt("/");
    return fmt("%.*s", (int)(s - path), path);
}

static int run_compare(const CliOptions *o, const char *self)
{
    char *scene = cli_scene_path(o->input);
    if (access(scene, R_OK) != 0) {
        fprintf(stderr, "prt: cannot read scene file '%s': %s\n", o->input, strerror(errno));
        free(scene);
        return 2;
    }
    char *dir;
    int temp_dir = !o->keep_dir;
    if (o->keep_dir) {
        dir = fmt("%s", o->keep_dir);
        if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
            fprintf(stderr, "prt: cannot create directory '%s': %s\n", dir, strerror(errno));
            free(dir);
            free(scene);
            return 2;
        }
    } else {
        const char *tmp = getenv("TMPDIR");
        dir = fmt("%s/prt-compare-XXXXXX", tmp && *tmp ? tmp : "/tmp");
        if (!mkdtemp(dir)) {
            fprintf(stderr, "prt: cannot create a temporary directory: %s\n", strerror(errno));
            free(dir);
            free(scene);
            return 2;
        }
    }
    char *pov_png = fmt("%s/povray.png", dir), *prt_png = fmt("%s/prt.png", dir);
    char *pov_log = fmt("%s/povray.log", dir), *prt_log = fmt("%s/prt.log", dir);
    unlink(pov_png);
    unlink(prt_png);

    struct sigaction sa, old_int, old_term;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);

    CliStrList common = {0}, pov = {0}, mine = {0};
    common_args(o, &common);
    char *s;
    /* POV-Ray */
    cli_strlist_add(&pov, o->povray ? o->povray : "povray");
    s = fmt("+I%s", scene), cli_strlist_add(&pov, s), free(s);
    for (int i = 0; i < common.n; i++)
        cli_strlist_add(&pov, common.v[i]);
    {
        /* POV-Ray looks in the current directory, not the scene's: give it the scene's too,
         * then the directories prt searches by default. */
        char *sd = dir_of(scene);
        s = fmt("+L%s", sd), cli_strlist_add(&pov, s), free(s), free(sd);
        const char *env = getenv("POVINC");
        if (env && *env) {
            char *copy = fmt("%s", env), *save = NULL;
            for (char *d = strtok_r(copy, ":", &save); d; d = strtok_r(NULL, ":", &save))
                s = fmt("+L%s", d), cli_strlist_add(&pov, s), free(s);
            free(copy);
        }
        cli_strlist_add(&pov, "+L" CLI_STD_INCLUDE);
    }
    cli_strlist_add(&pov, "-D");
    cli_strlist_add(&pov, "-V");
    cli_strlist_add(&pov, "+FN");
    s = fmt("+O%s", pov_png), cli_strlist_add(&pov, s), free(s);
    /* prt */
    cli_strlist_add(&mine, self);
    cli_strlist_add(&mine, scene);
    for (int i = 0; i < common.n; i++)
        cli_strlist_add(&mine, common.v[i]);
    if (o->texture_filter)
        cli_strlist_add(&mine, "--texture-filter=mipmap");
    cli_strlist_add(&mine, "-q");
    cli_strlist_add(&mine, "-o");
    cli_strlist_add(&mine, prt_png);
    null_terminate(&pov);
    null_terminate(&mine);

    int rc = 2;
    double t_pov = 0, t_prt = 0;
    img_preload();      /* OpenImageIO loads on a thread while the two renderers run */
    int st_pov = run_child(pov.v, pov_log, &t_pov);
    int ok = !cmp_interrupted && render_ok("povray", st_pov, pov_log, pov_png);
    int st_prt = ok ? run_child(mine.v, prt_log, &t_prt) : -1;
    ok = ok && !cmp_interrupted && render_ok("prt", st_prt, prt_log, prt_png);
    if (cmp_interrupted) {
        fputs("prt: interrupted\n", stderr);
        rc = 130;
    } else if (ok) {
        ImgBuf a = {0}, b = {0};
        ImgDiff d;
        char err[1024];
        if (img_read(pov_png, &a, err, sizeof err) != 0 || img_read(prt_png, &b, err, sizeof err) != 0) {
            fprintf(stderr, "prt: %s\n", err);
        } else if (img_compare(&a, &b, CMP_THRESH, &d, o->diff_path, err, sizeof err) != 0) {
            fprintf(stderr, "prt: %s\n", err);
            if (a.width != b.width || a.height != b.height) {
                fprintf(stdout, "result FAIL\n");
                rc = 1;
            }
        } else {
            int pass = d.psnr >= o->min_psnr && d.frac_off <= o->max_off;
            printf("psnr %.2f dB\n", d.psnr);
            printf("rms %.4f\n", d.rms);
            printf("max %.4f\n", d.max_err);
            printf("off %.4f (%ld of %ld pixels > %g)\n", d.frac_off, d.pixels_off,
                   (long)a.width * (long)a.height, CMP_THRESH);
            printf("time povray %.3f s  prt %.3f s  ratio %.3f\n", t_pov, t_prt,
                   t_pov > 0 ? t_prt / t_pov : 0.0);
            printf("result %s\n", pass ? "PASS" : "FAIL");
            rc = pass ? 0 : 1;
        }
        img_free(&a);
        img_free(&b);
    }
    fflush(stdout);

    unlink(pov_log);
    unlink(prt_log);
    if (temp_dir) {
        unlink(pov_png);
        unlink(prt_png);
        rmdir(dir);
    }
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
    cli_strlist_free(&common);
    cli_strlist_free(&pov);
    cli_strlist_free(&mine);
    free(pov_png);
    free(prt_png);
    free(pov_log);
    free(prt_log);
    free(dir);
    free(scene);
    return rc;
}

int cli_run_compare(const CliOptions *o, const char *self)
{
    int rc = run_compare(o, self);
    img_preload_wait();     /* a load that was started must end before prt exits */
    return rc;
}
