/* The C library for `tutor import-c`: what a GLUT program's main() and keyboard() use. */
#ifndef TUTOR_STDIO_H
#define TUTOR_STDIO_H
#include <stddef.h>
typedef struct tutor_file FILE;
extern FILE *stdin;
extern FILE *stdout;
extern FILE *stderr;
#define EOF (-1)
#endif
