/* arena.h — bump allocator for AST nodes and other long-lived, never-individually-freed data. */
#ifndef PRT_ARENA_H
#define PRT_ARENA_H

#include <stddef.h>

typedef struct Arena Arena;

Arena *arena_new(void);
void arena_free(Arena *a);
void *arena_alloc(Arena *a, size_t n);          /* zeroed, aligned to 16 */
char *arena_strndup(Arena *a, const char *s, size_t n);
char *arena_strdup(Arena *a, const char *s);

#endif
