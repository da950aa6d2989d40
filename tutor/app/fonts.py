"""The CJK font the Chinese UI needs: where it is on Windows, macOS and Linux, and loading it into imgui.

imgui 1.92 (imgui-bundle 1.92+) builds its font atlas on demand: a glyph is
rasterized the first time a frame draws it, so only the characters the window
shows (those of the catalog's strings that are on screen) take atlas space,
never the font's 20,000-odd ideographs.  The CJK font is merged into the
default font and into the code font, after each, at each one's size: the
Latin text keeps each font's glyphs and only the characters it lacks come
from the CJK font.

``$TUTOR_CJK_FONT`` names a font file to use instead of the search (empty:
use none, as on a machine without one).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

CODE_SIZE = 16.0  #: the code font's size in pixels (Inconsolata, the command panel and its tooltips)

# Well-known places, most wanted first: Noto Sans CJK and WenQuanYi on Linux
# (Debian/Ubuntu, Fedora, Arch), Microsoft YaHei and SimHei on Windows, PingFang on macOS.
LINUX_FONTS = (
    "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc",
    "/usr/share/fonts/google-noto-cjk/NotoSansCJK-Regular.ttc",
    "/usr/share/fonts/noto-cjk/NotoSansCJK-Regular.ttc",
    "/usr/share/fonts/truetype/wqy/wqy-microhei.ttc",
    "/usr/share/fonts/wenquanyi/wqy-microhei/wqy-microhei.ttc",
    "/usr/share/fonts/truetype/wqy/wqy-zenhei.ttc",
)
WINDOWS_FONTS = ("msyh.ttc", "msyh.ttf", "simhei.ttf")  # in %WINDIR%\Fonts
MACOS_FONTS = (
    "/System/Library/Fonts/PingFang.ttc",
    "/System/Library/Fonts/STHeiti Medium.ttc",
    "/Library/Fonts/Arial Unicode.ttf",
)


def candidates(platform: str | None = None, environ: dict | None = None) -> list[Path]:
    """The font files to try on ``platform`` (``sys.platform``), in order."""
    platform = sys.platform if platform is None else platform
    env = os.environ if environ is None else environ
    if platform.startswith("win"):
        root = Path(env.get("WINDIR", "C:\\Windows")) / "Fonts"
        return [root / name for name in WINDOWS_FONTS]
    if platform == "darwin":
        return [Path(p) for p in MACOS_FONTS]
    return [Path(p) for p in LINUX_FONTS]


def _fontconfig_match() -> Path | None:
    """fontconfig's choice of a Simplified Chinese font (Linux and BSDs), or None."""
    if shutil.which("fc-match") is None:
        return None
    try:
        out = subprocess.run(["fc-match", "-f", "%{file}", ":lang=zh-cn"], capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return None
    path = Path(out.stdout.strip())
    # fc-match always answers; a font without CJK (DejaVu) is no answer
    if out.returncode == 0 and path.suffix.lower() in (".ttc", ".ttf", ".otf") and path.is_file():
        for hint in ("cjk", "wqy", "hei", "song", "ming", "kai", "droidsansfallback", "pingfang", "yahei"):
            if hint in path.name.lower():
                return path
    return None


def find_cjk_font(environ: dict | None = None) -> Path | None:
    """The CJK font file the window uses, or None when the system has none."""
    env = os.environ if environ is None else environ
    if "TUTOR_CJK_FONT" in env:
        chosen = env["TUTOR_CJK_FONT"]
        return Path(chosen) if chosen and Path(chosen).is_file() else None
    for path in candidates(environ=env):
        if path.is_file():
            return path
    return _fontconfig_match()


@dataclass
class FontReport:
    """What loading the CJK font cost: the file, the seconds load_font took, and the atlas it left."""

    path: Path | None = None
    load_s: float = 0.0
    error: str = ""

    def line(self, atlas: tuple[int, int] | None = None) -> str:
        if self.path is None:
            return "CJK font: none found" + (f" ({self.error})" if self.error else "")
        text = f"CJK font: {self.path.name}, loaded in {self.load_s * 1000:.1f} ms"
        if atlas is not None:
            w, h = atlas
            text += f"; font atlas {w}x{h} RGBA = {w * h * 4 / 2**20:.2f} MB"
        return text


def load_cjk(size: float, path: Path | None) -> FontReport:
    """Merge the CJK font ``path`` into the font loaded last (imgui's default), at ``size`` pixels."""
    from imgui_bundle import hello_imgui

    report = FontReport(path)
    if report.path is None:
        return report
    params = hello_imgui.FontLoadingParams()
    params.merge_to_last_font = True
    params.inside_assets = False
    t0 = time.perf_counter()
    try:
        hello_imgui.load_font(str(report.path), size, params)
    except Exception as e:  # an unreadable or broken font file: no Chinese, English stays
        report.error = f"{report.path}: {e}"
        report.path = None
    report.load_s = time.perf_counter() - t0
    return report


def atlas_size() -> tuple[int, int] | None:
    """The font atlas texture's size in pixels now (it grows as glyphs are first drawn)."""
    from imgui_bundle import imgui

    tex = imgui.get_io().fonts.tex_data
    return None if tex is None else (int(tex.width), int(tex.height))
