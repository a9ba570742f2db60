// Blinn-Phong: Lambert + specular × Σ radiance · max(n·h, 0)^shininess.

fn blinn_phong_fragment(in: SurfaceVaryings, input: FragmentInput) -> vec4<f32> {
    let albedo = instance.base_color * in.color;
    let n = safe_normalize(in.world_normal);
    let light = light_surface(in.world_position, n, true);
    let rgb = albedo.rgb * (frame.ambient + light.diffuse) + instance.specular * light.specular;
    return vec4<f32>(rgb, albedo.a);
}
