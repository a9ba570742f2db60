// Debug view: the unit world-space normal mapped to colour, n · 0.5 + 0.5.
@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let n = safe_normalize(in.world_normal);
    return vec4<f32>(n * 0.5 + vec3<f32>(0.5), 1.0);
}
