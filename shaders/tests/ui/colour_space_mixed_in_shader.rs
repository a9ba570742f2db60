// An sRGB-encoded colour used in a shader: shading happens in linear light.

shaders::shader! {

    pub fn brighten(c: Color<Srgb>) -> Color<Srgb> {
        c * 2.0
    }
}

fn main() {}
