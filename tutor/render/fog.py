"""The fog's uniforms (tutor/shaders/fog.glsl), folded on the CPU as Mesa folds them (no GL here).

Mesa hands its fixed-function fog a parameter vector it computes once per state
change (src/mesa/program/prog_statevars.c, STATE_FOG_PARAMS_OPTIMIZED), in float32:
linear fog is one multiply-add, ``f = z * s + END * -s`` with ``s = -1 / (END - START)``,
which is GL's ``(END - z) / (END - START)``; where END == START, Mesa takes ``s = 1``, so
that f = z - END: fog nearer than END, none beyond it (measured: tests/test_fog.py).
GL clamps the fog color to 0..1 when it is set.
"""

from __future__ import annotations

import numpy as np

from ..scene import Scene


def fog_uniforms(scene: Scene) -> dict[str, bytes]:
    """``u_fog_color`` and ``u_fog_params`` of the scene's fog (none without GL_FOG)."""
    fog = scene.fog
    if not fog.enabled:
        return {}
    start, end = np.float32(fog.start), np.float32(fog.end)
    scale = np.float32(1.0) if end == start else np.float32(-1.0) / (end - start)
    color = np.clip(np.asarray(fog.color, dtype=np.float64), 0.0, 1.0)
    return {
        "u_fog_color": np.asarray(color, dtype=np.float32).tobytes(),
        "u_fog_params": np.asarray((fog.density, scale, end * -scale), dtype=np.float32).tobytes(),
    }
