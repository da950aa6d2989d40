/* <bits/stdc++.h> (GCC's all-in-one header), the stand-in of import-c: the C library of the other
   stand-ins; the C++ library's classes are refused where the program uses them */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <limits.h>
#include <float.h>
#include <ctype.h>
#include <assert.h>
