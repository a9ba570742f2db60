//! Screen-space text: glyph quads whose vertex positions are framebuffer
//! pixels, sampled from the font atlas (see [`crate::text`]).

crate::shader! {
    #![wide]
    use typed_math::{ClipPoint, Color, LinearRgba, Point2};
    use crate::{Texture, Uv, Vertex};

    crate::wgsl_struct! {
        /// The viewport the text is laid out in, in pixels.
        pub struct TextParams {
            /// Target width in pixels.
            pub width: f32,
            /// Target height in pixels.
            pub height: f32,
        }
    }

    crate::varyings! {
        /// Colour and atlas coordinates of a glyph corner.
        pub struct TextVaryings {
            /// Text colour (linear, straight alpha).
            pub color: Color<LinearRgba>,
            /// Atlas coordinates.
            pub uv: Point2<Uv>,
            /// Explicit padding to the colour's 16-byte alignment.
            pub _pad: Point2<Uv>,
        }
    }

    /// Pixel position (x right, y down, from the top-left) to clip space,
    /// in front of everything (depth 0).
    #[vertex]
    pub fn vertex(material: &TextParams, v: Vertex) -> (ClipPoint, TextVaryings) {
        let x = v.position.x() / material.width * 2.0 - 1.0;
        let y = 1.0 - v.position.y() / material.height * 2.0;
        let out = TextVaryings { color: v.color, uv: v.uv, _pad: v.uv };
        (ClipPoint::new(x, y, 0.0, 1.0), out)
    }

    /// The glyph's coverage (atlas alpha) in the text colour.
    #[fragment]
    pub fn fragment(atlas: &Texture, v: TextVaryings) -> Color<LinearRgba> {
        let texel = atlas.sample(v.uv);
        v.color.with_alpha(v.color.a() * texel.a())
    }
}
