/* Read for Visual Studio's precompiled headers ("stdafx.h", "pch.h"): nothing a program's scene needs. */
