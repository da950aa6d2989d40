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
/* More of the Windows data types GLUT homework declares its variables with (names and C types from
 * Microsoft's "Windows Data Types" page and the Windows SDK's winnt.h/windef.h/wingdi.h; the handles are
 * pointers the program never dereferences, so void * stands for each). */
typedef unsigned char UCHAR;
typedef unsigned short USHORT;
typedef unsigned int UINT;
typedef unsigned long ULONG;
typedef char CHAR;
typedef short SHORT;
typedef int INT;
typedef long LONG;
typedef float FLOAT;
typedef BYTE BOOLEAN;
typedef void *PVOID;
typedef void *LPVOID;
typedef char *LPSTR;
typedef const char *LPCSTR;
typedef void *HANDLE;
typedef HANDLE HWND;
typedef HANDLE HDC;
typedef HANDLE HGLRC;
typedef HANDLE HINSTANCE;
typedef HANDLE HBITMAP;
typedef unsigned long long WPARAM;
typedef long long LPARAM;
typedef long long LRESULT;
#define MAX_PATH 260
#define BI_RGB 0L
/* wingdi.h's bitmap headers (programs that load a .bmp texture declare them; the file is never read). */
typedef struct tagBITMAPFILEHEADER {
    WORD bfType;
    DWORD bfSize;
    WORD bfReserved1;
    WORD bfReserved2;
    DWORD bfOffBits;
} BITMAPFILEHEADER;
typedef struct tagBITMAPINFOHEADER {
    DWORD biSize;
    LONG biWidth;
    LONG biHeight;
    WORD biPlanes;
    WORD biBitCount;
    DWORD biCompression;
    DWORD biSizeImage;
    LONG biXPelsPerMeter;
    LONG biYPelsPerMeter;
    DWORD biClrUsed;
    DWORD biClrImportant;
} BITMAPINFOHEADER;
typedef struct tagRGBQUAD {
    BYTE rgbBlue;
    BYTE rgbGreen;
    BYTE rgbRed;
    BYTE rgbReserved;
} RGBQUAD;
/* winbase.h's memory macros: the C library's memset/memcpy (windows.h brings in <string.h> for them). */
#include <string.h>
#define ZeroMemory(dest, length) memset((dest), 0, (length))
#define FillMemory(dest, length, fill) memset((dest), (fill), (length))
#define CopyMemory(dest, src, length) memcpy((dest), (src), (length))
#define MoveMemory(dest, src, length) memmove((dest), (src), (length))
DWORD GetTickCount(void);
#endif
