//! Sprites: unlit texture × vertex colour, for camera-facing quads drawn
//! with alpha blending (see [`crate::sprites`]).

crate::shader! {
    #![wide]
    use typed_math::{ClipPoint, Color, LinearRgba, Point2};
    use crate::shader_ops::prelude::*;
    use crate::{InstanceUniforms, Texture, Uv, Vertex};

    crate::varyings! {
        /// Texture coordinates and colour of a sprite corner.
        pub struct SpriteVaryings {
            /// Sprite colour (linear, straight alpha).
            pub color: Color<LinearRgba>,
            /// Texture coordinates.
            pub uv: Point2<Uv>,
            /// Explicit padding to the colour's 16-byte alignment.
            pub _pad: Point2<Uv>,
        }
    }

    /// The quad corner to clip space; uv and colour through.
    #[vertex]
    pub fn vertex(instance: &InstanceUniforms, v: Vertex) -> (ClipPoint, SpriteVaryings) {
        let out = SpriteVaryings { color: v.color, uv: v.uv, _pad: v.uv };
        (instance.model_to_clip.project(v.position), out)
    }

    /// Texel × base colour × sprite colour, unlit.
    #[fragment]
    pub fn fragment(
        instance: &InstanceUniforms,
        sprite: &Texture,
        v: SpriteVaryings,
    ) -> Color<LinearRgba> {
        sprite.sample(v.uv) * instance.base_color * v.color
    }
}
