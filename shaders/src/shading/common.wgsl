// Shared by every shading model: bindings, the vertex stage and lighting.
// The struct declarations and constants above this file are generated from
// the Rust types in `uniforms.rs` (see `layout.rs`).

@group(0) @binding(0) var<uniform> frame: FrameUniforms;
@group(1) @binding(0) var<uniform> instance: InstanceUniforms;

struct VertexOutput {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) color: vec4<f32>,
}

@vertex
fn vs_main(v: Vertex) -> VertexOutput {
    var out: VertexOutput;
    out.clip_position = instance.model_to_clip * vec4<f32>(v.position, 1.0);
    out.world_position = (instance.model_to_world * vec4<f32>(v.position, 1.0)).xyz;
    out.world_normal = instance.normal_matrix * v.normal;
    out.uv = v.uv;
    out.color = v.color;
    return out;
}

// Unit vector along v, or zero for a zero vector (never NaN).
fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let len2 = dot(v, v);
    if len2 > 0.0 {
        return v / sqrt(len2);
    }
    return vec3<f32>(0.0);
}

struct Lighting {
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

// Sum over the lights of the Lambert term and, if asked, the Blinn-Phong
// specular term, at world position p with unit normal n.
fn light_surface(p: vec3<f32>, n: vec3<f32>, with_specular: bool) -> Lighting {
    var result = Lighting(vec3<f32>(0.0), vec3<f32>(0.0));
    let to_eye = safe_normalize(frame.camera_position - p);
    let count = min(frame.light_count, MAX_LIGHTS);
    for (var i = 0u; i < count; i++) {
        let light = frame.lights[i];
        var radiance = light.color * light.intensity;
        var l = light.to_light;
        if light.kind == LIGHT_POINT {
            let d = light.position - p;
            l = safe_normalize(d);
            radiance = radiance / (1.0 + dot(d, d));
        }
        let n_dot_l = max(dot(n, l), 0.0);
        result.diffuse += radiance * n_dot_l;
        if with_specular && n_dot_l > 0.0 {
            let h = safe_normalize(l + to_eye);
            let n_dot_h = max(dot(n, h), 0.0);
            if n_dot_h > 0.0 {
                result.specular += radiance * pow(n_dot_h, instance.shininess);
            }
        }
    }
    return result;
}
