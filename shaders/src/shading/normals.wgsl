// Debug view: the unit world-space normal mapped to colour, n · 0.5 + 0.5.

fn normals_fragment(in: SurfaceVaryings, input: FragmentInput) -> vec4<f32> {
    let n = safe_normalize(in.world_normal);
    return vec4<f32>(n * 0.5 + vec3<f32>(0.5), 1.0);
}
