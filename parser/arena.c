/* arena.c — bump allocator: large chunks, 16-byte aligned zeroed allocations, freed all at once. */
#include <stdlib.h>
#include <string.h>
#include <stdio.h>
#include <stdint.h>
#include <sys/mman.h>
#include "parser/arena.h"

/* A chunk is a header followed by its data. Chunks grow geometrically (64 KiB to 8 MiB); big
 * ones are 2 MiB-aligned mmaps advised as huge pages, since a big mesh makes the AST hundreds of
 * megabytes and page faults would otherwise dominate parsing. */
typedef struct Chunk {
    struct Chunk *next;
    size_t size, used;    /* data bytes */
    void *map;            /* mmap base (NULL: malloc'd) */
    size_t maplen;
    max_align_t pad[];
} Chunk;

struct Arena { Chunk *head; size_t next_size; };

enum { ARENA_CHUNK = 1 << 16, ARENA_MAX_CHUNK = 8 << 20, HUGE = 2 << 20 };

#define HDR ((sizeof(Chunk) + 15) & ~(size_t)15)

static Chunk *chunk_new(size_t sz)
{
    Chunk *c;
    if (sz + HDR >= HUGE) {
        size_t len = (sz + HDR + HUGE - 1) & ~(size_t)(HUGE - 1);
        size_t maplen = len + HUGE;
        char *m = mmap(NULL, maplen, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (m == MAP_FAILED) { fputs("prt: out of memory\n", stderr); abort(); }
        char *al = (char *)(((uintptr_t)m + HUGE - 1) & ~(uintptr_t)(HUGE - 1));
#ifdef MADV_HUGEPAGE
        madvise(al, len, MADV_HUGEPAGE);
#endif
        c = (Chunk *)al;
        c->map = m;
        c->maplen = maplen;
        c->size = len - HDR;
    } else {
        c = calloc(1, HDR + sz);
        if (!c) { fputs("prt: out of memory\n", stderr); abort(); }
        c->map = NULL;
        c->size = sz;
    }
    c->used = 0;
    c->next = NULL;
    return c;
}

static void chunk_free(Chunk *c)
{
    if (c->map) munmap(c->map, c->maplen);
    else free(c);
}

Arena *arena_new(void)
{
    Arena *a = calloc(1, sizeof *a);
    if (!a) abort();
    a->next_size = ARENA_CHUNK;
    return a;
}

void arena_free(Arena *a)
{
    if (!a) return;
    for (Chunk *c = a->head, *n; c; c = n) { n = c->next; chunk_free(c); }
    free(a);
}

void *arena_alloc(Arena *a, size_t n)
{
    n = (n + 15) & ~(size_t)15;
    Chunk *c = a->head;
    if (!c || c->size - c->used < n) {
        if (n > a->next_size / 4) { /* big block: its own chunk, below the current one */
            Chunk *nc = chunk_new(n);
            nc->used = n;
            if (c) { nc->next = c->next; c->next = nc; }
            else a->head = nc;
            return (char *)nc + HDR;
        }
        Chunk *nc = chunk_new(a->next_size - HDR);
        if (a->next_size < ARENA_MAX_CHUNK) a->next_size *= 2;
        nc->next = c;
        a->head = c = nc;
    }
    void *p = (char *)c + HDR + c->used;
    c->used += n;
    return p;
}

char *arena_strndup(Arena *a, const char *s, size_t n)
{
    char *p = arena_alloc(a, n + 1);
    memcpy(p, s, n);
    p[n] = '\0';
    return p;
}

char *arena_strdup(Arena *a, const char *s)
{
    return arena_strndup(a, s, strlen(s));
}
