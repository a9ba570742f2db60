// Lambert: albedo × (ambient + Σ radiance · max(n·l, 0)).

fn lambert_fragment(in: SurfaceVaryings, input: FragmentInput) -> vec4<f32> {
    let albedo = instance.base_color * in.color;
    let n = safe_normalize(in.world_normal);
    let light = light_surface(in.world_position, n, false);
    return vec4<f32>(albedo.rgb * (frame.ambient + light.diffuse), albedo.a);
}
