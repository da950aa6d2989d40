/* <windows.h> for `tutor import-c`: what GLUT programs written on Windows use of it -- the calling
 * conventions in callbacks' declarations (WINAPI, CALLBACK, APIENTRY, WINGDIAPI: empty, as on other
 * systems), a few types, and Sleep (nothing to wait for: the scene is the first frame).  The target stays
 * Linux with freeglut: _WIN32 is not defined. */
#ifndef TUTOR_WINDOWS_H
#define TUTOR_WINDOWS_H
#define WINAPI
#define CALLBACK
#define APIENTRY
#define WINGDIAPI
typedef unsigned long DWORD;
typedef int BOOL;
typedef unsigned char BYTE;
typedef unsigned short WORD;
#define TRUE 1
#define FALSE 0
void Sleep(DWORD milliseconds);
#endif
