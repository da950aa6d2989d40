"""GLSL chunks emulating the fixed-function pipeline, and the program variants (keys -> sources)."""
