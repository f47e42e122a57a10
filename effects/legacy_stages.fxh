// legacy_stages.fxh -- texture-stage macros in the style of 2003-era engine headers.
// Each macro expands to a run of state assignments, written inside a pass.

#ifndef LEGACY_STAGES_FXH
#define LEGACY_STAGES_FXH

// One texture stage: colour op and its two arguments.
#define LS_COLORSTAGE(s, op, a1, a2) \
    ColorOp[s] = op; ColorArg1[s] = a1; ColorArg2[s] = a2;

// One texture stage: alpha op and its two arguments.
#define LS_ALPHASTAGE(s, op, a1, a2) \
    AlphaOp[s] = op; AlphaArg1[s] = a1; AlphaArg2[s] = a2;

// Pass the stage's colour and alpha straight through from the stage before.
#define LS_PASSTHROUGH(s) \
    LS_COLORSTAGE(s, SelectArg1, Current, Current) \
    LS_ALPHASTAGE(s, SelectArg1, Current, Current)

// End the chain at stage s.
#define LS_END(s) ColorOp[s] = Disable; AlphaOp[s] = Disable;

// Bind a texture with trilinear filtering, wrapping.
#define LS_TRILINEAR(s, tex) \
    Texture[s] = <tex>; \
    MinFilter[s] = Linear; MagFilter[s] = Linear; MipFilter[s] = Linear; \
    AddressU[s] = Wrap; AddressV[s] = Wrap;

// The fixed-function pixel pipeline, no pixel shader.
#define LS_FIXED_FUNCTION(vs) \
    VertexShader = compile vs_1_1 vs(); \
    PixelShader = NULL;

// A procedural texture: the texture name##Map, its texels from the HLSL function fn.
#define LS_PROCEDURAL(name, fn, size) \
    texture name##Map < string function = #fn; int width = size; int height = size; >;

// A sampler named name##Sampler over tex, with one filter for minification and magnification.
#define LS_SAMPLER(name, tex, filter, address) \
    sampler name##Sampler = sampler_state \
    { \
        Texture = <tex>; \
        MinFilter = filter; MagFilter = filter; MipFilter = None; \
        AddressU = address; AddressV = address; \
    };

#endif // LEGACY_STAGES_FXH
