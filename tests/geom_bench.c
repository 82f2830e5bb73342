/* geom_bench.c — prints rays/second of rt_intersect on 100 000 random small spheres (not a test).
 * usage: geom_bench [threads] [c|r]   (c: coherent scanline-order rays, r: random directions) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <pthread.h>
#include "render/accel.h"

static uint64_t seed = 88172645463325252ull;
static double rnd(void)
{
    seed ^= seed << 13; seed ^= seed >> 7; seed ^= seed << 17;
    return (double)(seed >> 11) * (1.0 / 9007199254740992.0);
}
static double now(void)
{
    struct timespec ts;
    clock_gettime(getenv("GEOM_BENCH_CPU") ? CLOCK_PROCESS_CPUTIME_ID : CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

enum { NSPH = 100000, NRAYS = 2000000 };
static RtRay *rays;
static const RtAccel *acc;

typedef struct Job { int first, count; long hits; } Job;

static void *run(void *arg)
{
    Job *j = arg;
    RtHit h;
    for (int i = j->first; i < j->first + j->count; i++)
        if (rt_intersect(acc, &rays[i], 1e-4, HUGE_VAL, RT_RAY_CAMERA, &h))
            j->hits++;
    return NULL;
}

int main(int argc, char **argv)
{
    int threads = argc > 1 ? atoi(argv[1]) : 1;
    RgObject *sp = calloc(NSPH, sizeof *sp);
    RgObject **list = calloc(NSPH, sizeof *list);
    for (int i = 0; i < NSPH; i++) {
        sp[i].kind = RG_SPHERE;
        sp[i].u.sphere.center = v3(rnd() * 100 - 50, rnd() * 100 - 50, rnd() * 100 - 50);
        sp[i].u.sphere.radius = 0.1 + 0.4 * rnd();
        list[i] = &sp[i];
    }
    RgScene sc;
    memset(&sc, 0, sizeof sc);
    sc.objects = list;
    sc.nobjects = NSPH;
    double t0 = now();
    RtAccel *a = rt_accel_build(&sc);
    double t1 = now();
    acc = a;
    rays = malloc(NRAYS * sizeof *rays);
    int coherent = argc > 2 && argv[2][0] == 'c';
    for (int i = 0; i < NRAYS; i++) {
        /* camera rays from outside into the cloud: in scanline order (coherent, as a render
         * shoots them: 2000 x 1000 pixels) or in random directions (incoherent) */
        rays[i].o = v3(0, 0, -120);
        if (coherent)
            rays[i].d = v3_norm(v3((i % 2000) / 2000.0 - 0.5, 0.5 - (i / 2000) / 1000.0, 1.0));
        else
            rays[i].d = v3_norm(v3(rnd() - 0.5, rnd() - 0.5, 1.0));
    }
    Job jobs[64];
    if (threads < 1) threads = 1;
    if (threads > 64) threads = 64;
    pthread_t th[64];
    double t2 = now();
    for (int i = 0; i < threads; i++) {
        jobs[i].first = i * (NRAYS / threads);
        jobs[i].count = NRAYS / threads;
        jobs[i].hits = 0;
        pthread_create(&th[i], NULL, run, &jobs[i]);
    }
    long hits = 0;
    for (int i = 0; i < threads; i++) {
        pthread_join(th[i], NULL);
        hits += jobs[i].hits;
    }
    double t3 = now();
    RtAccelStats s;
    rt_accel_stats(a, &s);
    printf("geom_bench: %d spheres, build %.3f s; %d %s rays on %d thread(s): %.2f M rays/s "
           "(%.1f%% hit, %.1f node visits and %.1f prim tests per ray)\n",
           NSPH, t1 - t0, NRAYS, coherent ? "coherent" : "random", threads, NRAYS / (t3 - t2) * 1e-6, 100.0 * hits / NRAYS,
           (double)s.node_visits / s.rays, (double)s.prim_tests / s.rays);
    rt_accel_free(a);
    free(rays);
    free(sp);
    free(list);
    return 0;
}
