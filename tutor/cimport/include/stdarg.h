/* <stdarg.h> for `tutor import-c` (freeglut's demos include it for their text helpers): the names, so that
 * such a helper parses; a call that reads its arguments is not followed. */
#ifndef TUTOR_STDARG_H
#define TUTOR_STDARG_H
typedef struct tutor_va_list *va_list;
#define va_start(ap, last) ((void) 0)
#define va_end(ap) ((void) 0)
#define va_copy(dest, src) ((void) 0)
#define va_arg(ap, type) ((type) 0)
#endif
