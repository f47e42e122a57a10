// Shader model 2 assembly in named shader objects: a vs_2_0 vertex shader sums three directional lights in
// a `loop aL, i0` whose counter indexes the light registers (c[aL + 16], c[aL + 20]), and a ps_2_0 pixel
// shader modulates a texld by the lit colour. The pass binds the objects by name and feeds the registers.

float4x4 WorldViewProj : WorldViewProjection;
float4x4 World         : World;

float4 MakeTiles(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 f = frac(uv * 6.0);
    float grout = step(0.08, f.x) * step(0.08, f.y);
    float shade = 0.8 + 0.2 * sin(floor(uv.x * 6.0) * 1.7 + floor(uv.y * 6.0) * 2.3);
    return float4(lerp(float3(0.25, 0.24, 0.22), float3(0.92, 0.90, 0.86) * shade, grout), 1.0);
}

texture Tiles < string function = "MakeTiles"; int width = 128; int height = 128; >;

sampler TileSampler = sampler_state
{
    Texture = <Tiles>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
};

VertexShader ThreeLights = asm
{
    vs_2_0
    dcl_position  v0
    dcl_normal    v1
    dcl_texcoord0 v2
    defi i0, 3, 0, 1, 0            // three iterations, aL = 0, 1, 2
    def  c24, 0.12, 0.12, 0.14, 1  // ambient, alpha 1
    def  c25, 0, 0, 0, 0

    m4x4 oPos, v0, c0
    m3x3 r0.xyz, v1, c4            // world normal
    nrm  r1, r0
    mov  r2, c24
    loop aL, i0
        dp3 r3.x, r1, c[aL + 16]   // N.L of light aL
        max r3.x, r3.x, c25.x
        mad r2.xyz, r3.x, c[aL + 20], r2
    endloop
    mov  oD0, r2
    mov  oT0.xy, v2
};

PixelShader Textured = asm
{
    ps_2_0
    dcl     t0.xy
    dcl     v0
    dcl_2d  s0
    texld   r0, t0, s0
    mul     r0, r0, v0
    mov     oC0, r0
};

technique ThreeLightsTextured
{
    pass P0
    {
        VertexShaderConstant4[0]  = <WorldViewProj>;
        VertexShaderConstant4[4]  = <World>;
        // Three unit vectors towards the lights (c16..c18), then their colours (c20..c22).
        VertexShaderConstant[16]  = {-0.6, 0.64, -0.48, 0.0,  0.8, 0.0, -0.6, 0.0,  0.0, -0.8, -0.6, 0.0};
        VertexShaderConstant[20]  = {0.85, 0.80, 0.70, 0.0,  0.20, 0.35, 0.75, 0.0,  0.35, 0.20, 0.10, 0.0};
        Sampler[0] = (TileSampler);
        VertexShader = (ThreeLights);
        PixelShader  = (Textured);
    }
}
