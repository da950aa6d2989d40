/* <conio.h> for `tutor import-c`: the console functions of MS-DOS and Windows compilers (declared as in
 * Microsoft's UCRT conio.h, with their old names without the underscore; clrscr is Borland's).  GLUT
 * homework includes it for a getch() that waits for a key; reading a key is input at run time, which
 * stops the import where it is reached (after glutMainLoop it never is); writing to the console goes
 * nowhere. */
#ifndef TUTOR_CONIO_H
#define TUTOR_CONIO_H
int _getch(void);
int getch(void);
int _getche(void);
int getche(void);
int _kbhit(void);
int kbhit(void);
int _putch(int c);
int putch(int c);
int _cprintf(const char *format, ...);
int cprintf(const char *format, ...);
int _cputs(const char *text);
int cputs(const char *text);
void clrscr(void);
#endif
