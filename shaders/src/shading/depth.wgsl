// Debug view: the fragment's depth in [0, 1] (near = black) as grey.

fn depth_fragment(in: SurfaceVaryings, input: FragmentInput) -> vec4<f32> {
    return vec4<f32>(vec3<f32>(input.depth), 1.0);
}
