"""The HLSL/fx_2_0 language: grammar (fx.lark), parser to the AST, and lowering of the AST to the IR Effect."""
