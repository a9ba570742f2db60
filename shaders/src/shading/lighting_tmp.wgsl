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
