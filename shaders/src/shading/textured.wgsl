// Textured: Lambert lighting of texture × base colour × vertex colour.




fn textured_fragment(in: SurfaceVaryings, input: FragmentInput) -> vec4<f32> {
    let texel = textureSample(albedo, albedo_sampler, in.uv);
    let albedo = texel * instance.base_color * in.color;
    let n = safe_normalize(in.world_normal);
    let light = light_surface(in.world_position, n, false);
    return vec4<f32>(albedo.rgb * (frame.ambient + light.diffuse), albedo.a);
}
