// Debug view: the fragment's depth in [0, 1] (near = black) as grey.
@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    return vec4<f32>(vec3<f32>(in.clip_position.z), 1.0);
}
