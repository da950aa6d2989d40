"""``tutor bench accuracy --fit``: the row of ``tutor fit``'s choice, timed and measured as the sweep's rows.

The fitted scene is drawn in the sweep's own :class:`tutor.accuracy.sweep.Bench` (its frames
interleaved with the scene's own setting, the way the sweep interleaves its shadings) and
compared with the whole scene's truth, the one the fit verified against; the row's label is
``fit`` (the chart draws it as a diamond, :mod:`tutor.bench.accuracy_chart`).
"""

from __future__ import annotations


def fit_rows(scene, name: str, size, frames: int, bench) -> list[dict]:
    """One row (label "fit") when the fit passes, else none (a line says why)."""
    from ..accuracy.fit import fit
    from ..accuracy.sweep import make_row
    from ..accuracy.tessellation import CURVED, measure

    r = fit(scene, size, frames=max(3, min(frames, 15)), offscreen=bench.off)
    if not r.passed:
        print(f"{name}: fit: no shading brings the whole scene within {r.tolerance:g}/255 on "
              f"{100 * r.share:g}% of its pixels: no fit row")
        return []
    times = bench.time_frames([r.scene, scene], frames)[0]
    curved = [o for o in r.scene.objects if o.shape in CURVED]
    level = int(curved[0].arg(CURVED[curved[0].shape][0])) if curved else 0
    row = make_row(name, r.method, level, "fit", r.scene, times, measure(bench.off, r.truth, r.scene))
    print(f"{name}: fit: {r.method} shading, {r.triangles_before:,} -> {r.triangles_after:,} triangles, "
          f"{100 * r.candidates[r.method].within:.2f}% of the object pixels within {r.tolerance:g}/255")
    return [row]
