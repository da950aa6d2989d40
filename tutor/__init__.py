"""The OpenGL lighting tutor."""

__version__ = "0.1.0"
