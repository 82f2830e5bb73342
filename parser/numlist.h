/* numlist.h — packed runs of literal numbers and vectors (A_NUMLIST): the number syntax shared
 * with the lexer, the scan that finds a run, and the decoder the evaluator reads it with. */
#ifndef PRT_NUMLIST_H
#define PRT_NUMLIST_H

#include <stddef.h>
#include <stdint.h>

/* The value of a number literal s[0..n) as the lexer reads it ({DIG}+(.{DIG}*)?{EXP}? or
 * .{DIG}+{EXP}?): correctly rounded. */
double prs_number(const char *s, size_t n);

/* Length of the number literal at t[i] (the longest match of the lexer's number rule), or 0. */
uint32_t prs_number_len(const char *t, uint32_t len, uint32_t i);

/* From offset i (just after the '{' of a list block), the longest run of items that the
 * grammar would read as independent literal items: numbers (with an optional leading '-') and
 * vectors of 2 to 5 such numbers, separated by optional commas (and space or comments). An item
 * that an operator continues (`1 - 2`, `<1,2,3> * 2`, `<1 -2 3>`) ends the run before it.
 * Returns the number of items (0: no run); [*beg, *end) = from the first item to the end of
 * the last. */
uint32_t prs_numlist_scan(const char *t, uint32_t len, uint32_t i, uint32_t *beg, uint32_t *end);

/* One item of a run: n == 0 a number (v[0]), else a vector of n components; [beg, end) its
 * bytes (a number's span starts at its '-'). */
typedef struct PrsNumItem {
    int n;
    double v[5];
    uint32_t beg, end;
    uint32_t cbeg[5], cend[5];   /* each component's bytes (vectors) */
} PrsNumItem;

/* Reads the items of a run [pos, end) of text t one by one. */
typedef struct PrsNumCursor {
    const char *t;
    uint32_t pos, end;
} PrsNumCursor;

/* The next item (1), or 0 at the end of the run. Only valid on a run prs_numlist_scan found. */
int prs_numlist_next(PrsNumCursor *c, PrsNumItem *out);

#endif
