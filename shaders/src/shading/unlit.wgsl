// Unlit: base colour × vertex colour.
@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    return instance.base_color * in.color;
}
