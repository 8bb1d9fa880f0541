/* Large zeroed arrays for the analyses' results (bigmem.c). */
#ifndef JETPACK_BIGMEM_H
#define JETPACK_BIGMEM_H

#include <stddef.h>

/* n * size zeroed bytes, aligned for any object; NULL if n * size
 * overflows or memory runs out (or n or size is 0).  Free with
 * jp_big_free, never free(). */
void *jp_big_calloc(size_t n, size_t size);
void jp_big_free(void *p);

#endif
