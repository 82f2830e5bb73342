/* source.h — the registry of loaded source texts, byte-offset spans and line/column lookup. */
#ifndef PRT_SOURCE_H
#define PRT_SOURCE_H

#include <stddef.h>
#include <stdint.h>

/* A span of source text: file id and byte offsets [beg, end). Line and column are computed
 * only when a message is printed. file == SRC_NONE means "no location" (built-ins). */
typedef struct Span {
    uint32_t file;
    uint32_t beg, end;
} Span;

#define SRC_NONE 0xffffffffu

typedef struct SrcFile {
    char *path;          /* as given or as resolved through the include path */
    char *text;          /* contents, NUL-terminated (len bytes before the NUL) */
    size_t len;
    uint32_t *line_starts; /* byte offset of the first byte of each line */
    size_t nlines;
    /* added 2026-12-14 (meshes): a big regular file is a read-only private mapping of the file
     * (text must not be written); map_len is its length (0: malloc'd text) */
    size_t map_len;
} SrcFile;

typedef struct SrcSet SrcSet;

SrcSet *src_new(void);
void src_free(SrcSet *s);

/* Reads a whole file; returns 0 and sets *id, or -1 with errno set. A file already loaded
 * under the same path returns its existing id. */
int src_load(SrcSet *s, const char *path, uint32_t *id);
/* Registers text that did not come from a file (REPL fragments, tests); copies it. */
uint32_t src_add_text(SrcSet *s, const char *name, const char *text, size_t len);
const SrcFile *src_get(const SrcSet *s, uint32_t id);
/* 1-based line and byte column of offset off in file. */
void src_linecol(const SrcSet *s, uint32_t file, uint32_t off, int *line, int *col);

/* Added 2026-12-14 (meshes): tells the registry that bytes [beg, end) of file are not needed
 * for now. For a mapped file the whole pages inside are dropped from memory (they are read
 * back from the file when touched again: the text stays valid); otherwise nothing happens. */
void src_release(const SrcSet *s, uint32_t file, uint32_t beg, uint32_t end);

/* Include path: directories searched, in order, after the including file's own directory.
 * src_find returns a malloc'd path of an existing file or NULL. */
void src_add_include_dir(SrcSet *s, const char *dir);
char *src_find(const SrcSet *s, const char *name, const char *from_file);

#endif
