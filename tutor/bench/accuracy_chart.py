"""The accuracy chart as a PNG (Pillow only): error against ms per frame, log scales, Pareto front marked.

One row of three panels per scene: mean error, max error (interior pixels,
in 1/255) and the share of interior pixels off by more than 2/255, each
against the median ms per frame.  Points are colored by method and labeled
by tessellation level; the Pareto front over all settings is the dark line
(the step curve of settings no other one beats on both axes); auto's
settings are stars, ``tutor fit``'s choice (``--fit``) a diamond.  Zero errors sit on the panel's floor (labeled "0").
"""

from __future__ import annotations

import math
from pathlib import Path

from PIL import Image, ImageDraw, ImageFont

COLORS = {"flat": (230, 120, 20), "smooth": (40, 100, 220), "per-pixel": (20, 150, 60)}
PANELS = (
    ("mean_interior", "mean error (1/255)", 0.01),
    ("max_interior", "max error (1/255)", 0.5),
    ("over2_interior", "share of pixels off by > 2/255", 1e-4),
)
PW, PH = 560, 420  # one panel
ML, MR, MT, MB = 78, 18, 40, 58


def _font(size: int, bold: bool = False):
    name = "DejaVuSans-Bold.ttf" if bold else "DejaVuSans.ttf"
    for base in ("/usr/share/fonts/truetype/dejavu/", ""):
        try:
            return ImageFont.truetype(base + name, size)
        except OSError:
            continue
    try:
        return ImageFont.load_default(size)
    except TypeError:
        return ImageFont.load_default()


def _decades(lo: float, hi: float):
    a, b = math.floor(math.log10(lo)), math.ceil(math.log10(hi))
    return a, max(b, a + 1)


def _ticks(a: int, b: int):
    """Tick values for a log axis from 10^a to 10^b: 1, 2, 5 per decade when few decades."""
    mult = (1, 2, 5) if b - a <= 3 else (1,)
    return [m * 10.0 ** e for e in range(a, b + 1) for m in mult if m * 10.0 ** e <= 10.0 ** b * 1.0001]


def _fmt(v: float) -> str:
    if v >= 1:
        return f"{v:g}"
    return f"{v:.0e}".replace("e-0", "e-") if v < 0.01 else f"{v:g}"


def _panel(draw: ImageDraw.ImageDraw, x0: int, y0: int, rows, key, title, floor, fonts, front_ids):
    from ..accuracy.sweep import pareto_front

    small, normal, bold = fonts
    ms = [r["ms"] for r in rows]
    xa, xb = _decades(min(ms) * 0.9, max(ms) * 1.1)
    vals = [max(r[key], floor) for r in rows]
    ya, yb = _decades(floor, max(vals) * 1.5)
    left, top = x0 + ML, y0 + MT
    right, bottom = x0 + PW - MR, y0 + PH - MB

    def X(v):
        return left + (math.log10(v) - xa) / (xb - xa) * (right - left)

    def Y(v):
        return bottom - (math.log10(max(v, floor)) - ya) / (yb - ya) * (bottom - top)

    draw.rectangle([left, top, right, bottom], outline=(0, 0, 0), fill=(255, 255, 255))
    for t in _ticks(xa, xb):
        x = X(t)
        draw.line([x, top, x, bottom], fill=(225, 225, 225))
        draw.text((x, bottom + 4), _fmt(t), fill=(0, 0, 0), font=small, anchor="mt")
    for t in _ticks(ya, yb):
        if t < floor * 0.999:
            continue
        y = Y(t)
        draw.line([left, y, right, y], fill=(225, 225, 225))
        label = "0" if abs(t - floor) < floor * 1e-6 else _fmt(t)
        draw.text((left - 5, y), label, fill=(0, 0, 0), font=small, anchor="rm")
    draw.text(((left + right) / 2, bottom + 24), "ms per frame (median)", fill=(0, 0, 0), font=normal, anchor="mt")
    draw.text(((left + right) / 2, y0 + 8), title, fill=(0, 0, 0), font=bold, anchor="mt")
    # Pareto front: a staircase through the front's points
    front = pareto_front(rows, key)
    pts = []
    for i, r in enumerate(front):
        x, y = X(r["ms"]), Y(r[key])
        if i:
            pts.append((x, pts[-1][1]))
        pts.append((x, y))
    if len(pts) > 1:
        pts.append((right, pts[-1][1]))
        draw.line(pts, fill=(60, 60, 60), width=2)
    for r in rows:
        x, y = X(r["ms"]), Y(r[key])
        c = COLORS.get(r["method"], (150, 60, 160))  # "per-object" (tutor fit): purple
        if r["label"].startswith("auto"):
            chosen = r["label"] == "auto"
            star = []
            for k in range(10):
                a = -math.pi / 2 + k * math.pi / 5
                rad = (10 if chosen else 8) if k % 2 == 0 else (4.5 if chosen else 3.5)
                star.append((x + rad * math.cos(a), y + rad * math.sin(a)))
            # auto's choice filled; the other shading's own auto tessellation hollow
            draw.polygon(star, fill=c if chosen else (246, 246, 246), outline=(0, 0, 0) if chosen else c)
            draw.text((x + 9, y + 6), f"auto {r['level']}" if chosen else f"({r['level']})",
                      fill=(0, 0, 0) if chosen else c, font=small, anchor="lt")
        elif r["label"] == "fit":  # tutor fit's choice for the whole scene: a diamond
            rad = 9
            draw.polygon([(x, y - rad), (x + rad, y), (x, y + rad), (x - rad, y)], fill=c, outline=(0, 0, 0))
            draw.text((x + 10, y - 10), f"fit {r['level']}", fill=(0, 0, 0), font=small, anchor="lb")
        else:
            on = id(r) in front_ids.get(key, ())
            rad = 5 if on else 4
            draw.ellipse([x - rad, y - rad, x + rad, y + rad], fill=c, outline=(0, 0, 0) if on else c)
            draw.text((x + 6, y - 6), str(r["level"]), fill=c, font=small, anchor="lb")


def save_chart(rows: list[dict], path) -> None:
    """Write the chart of ``rows`` (from one or more scenes) to ``path`` (PNG)."""
    from ..accuracy.sweep import pareto_front

    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    head = 34
    legend = 30
    img = Image.new("RGB", (PW * len(PANELS), (PH + head) * len(scenes) + legend), (246, 246, 246))
    draw = ImageDraw.Draw(img)
    fonts = (_font(12), _font(14), _font(15, bold=True))
    for si, name in enumerate(scenes):
        srows = [r for r in rows if r["scene"] == name]
        y0 = si * (PH + head)
        draw.text((10, y0 + 8), f"{name}: error against the ray-cast ground truth vs frame time; "
                  f"dark line = Pareto front, filled star = auto, hollow = the other shading's fewest slices, "
                  f"diamond = tutor fit, numbers = slices", fill=(0, 0, 0), font=fonts[2])
        front_ids = {key: {id(r) for r in pareto_front(srows, key)} for key, _, _ in PANELS}
        for pi, (key, title, floor) in enumerate(PANELS):
            _panel(draw, pi * PW, y0 + head, srows, key, title, floor, fonts, front_ids)
    y = img.height - legend + 6
    x = 12
    for m, c in COLORS.items():
        draw.ellipse([x, y + 3, x + 10, y + 13], fill=c)
        draw.text((x + 16, y), m, fill=(0, 0, 0), font=fonts[1])
        x += 130
    draw.text((x, y), "interior = pixels within 1 px of the exact silhouette left out; 0 drawn on the floor",
              fill=(0, 0, 0), font=fonts[0])
    path = Path(path)
    img.save(path, format="PNG")
