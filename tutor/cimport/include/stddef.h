#ifndef TUTOR_STDDEF_H
#define TUTOR_STDDEF_H
typedef unsigned long size_t;
typedef long ptrdiff_t;
#define NULL ((void *) 0)
#endif
