"""ffpipe: Direct3D 9 effect files and fixed-function texture stages on GLSL and a NumPy reference renderer."""

__version__ = "0.1.0"
