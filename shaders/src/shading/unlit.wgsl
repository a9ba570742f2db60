// Unlit: base colour × vertex colour.

fn unlit_fragment(in: SurfaceVaryings, input: FragmentInput) -> vec4<f32> {
    return instance.base_color * in.color;
}
