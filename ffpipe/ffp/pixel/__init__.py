"""The pixel half of the fixed-function lowering: the texture-stage chain (PixelShader = NULL) and what D3D9
does after any pixel stage (fog, alpha test)."""
