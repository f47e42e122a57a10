"""The vertex half of the fixed-function lowering (VertexShader = NULL): one module per concern, assembled
by `program.py`."""
