// Textured: Lambert lighting of texture × base colour × vertex colour.
@group(2) @binding(0) var albedo_texture: texture_2d<f32>;
@group(2) @binding(1) var albedo_sampler: sampler;

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let texel = textureSample(albedo_texture, albedo_sampler, in.uv);
    let albedo = texel * instance.base_color * in.color;
    let n = safe_normalize(in.world_normal);
    let light = light_surface(in.world_position, n, false);
    return vec4<f32>(albedo.rgb * (frame.ambient + light.diffuse), albedo.a);
}
