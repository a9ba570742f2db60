//! Cube maps on the CPU: Vulkan's face selection table (lavapipe's tie
//! order), seamless bilinear filtering across edges and corners, bounded
//! and validated faces, no panic on any direction.

use shaders::Image;
use shaders::cubemap::{CubeFace, CubeTexture, MAX_CUBE_SIDE, select_face};
use typed_math::{Color, LinearRgba, Srgba8, Vec3, World};

fn flat_faces(side: u32) -> CubeTexture {
    // Face k has red code 40·k + 10: distinct, and away from 0.
    let faces = CubeFace::ALL.map(|f| {
        let c = 40 * f.layer() as u8 + 10;
        Image::new(side, side, Color::<Srgba8>::new(c, 0, 0, 255)).unwrap()
    });
    CubeTexture::new(faces).unwrap()
}

fn face_red(k: usize) -> f32 {
    Color::<Srgba8>::new(40 * k as u8 + 10, 0, 0, 255)
        .to_linear()
        .r()
}

fn dir(x: f32, y: f32, z: f32) -> Vec3<World> {
    Vec3::new(x, y, z)
}

#[test]
fn faces_and_coordinates_follow_vulkans_table() {
    let g = glam::Vec3::new;
    // (direction, face, s, t): sc/tc per Vulkan, s = sc/2|ma| + 1/2.
    let cases = [
        (g(1.0, 0.5, 0.25), 0, 0.5 - 0.125, 0.5 - 0.25), // +X: (-z, -y)
        (g(-1.0, 0.5, 0.25), 1, 0.5 + 0.125, 0.5 - 0.25), // -X: (z, -y)
        (g(0.25, 1.0, 0.5), 2, 0.5 + 0.125, 0.5 + 0.25), // +Y: (x, z)
        (g(0.25, -1.0, 0.5), 3, 0.5 + 0.125, 0.5 - 0.25), // -Y: (x, -z)
        (g(0.25, 0.5, 1.0), 4, 0.5 + 0.125, 0.5 - 0.25), // +Z: (x, -y)
        (g(0.25, 0.5, -1.0), 5, 0.5 - 0.125, 0.5 - 0.25), // -Z: (-x, -y)
    ];
    for (d, face, s, t) in cases {
        assert_eq!(select_face(d), (face, s, t), "{d}");
        assert_eq!(select_face(d * 7.0), (face, s, t), "scaled {d}");
    }
    // Negative zero selects the negative face.
    assert_eq!(select_face(g(0.0, 0.0, -0.0)).0, 5);
}

#[test]
fn face_centres_read_their_face() {
    let cube = flat_faces(4);
    let centres = [
        dir(1.0, 0.0, 0.0),
        dir(-1.0, 0.0, 0.0),
        dir(0.0, 1.0, 0.0),
        dir(0.0, -1.0, 0.0),
        dir(0.0, 0.0, 1.0),
        dir(0.0, 0.0, -1.0),
    ];
    for (k, d) in centres.into_iter().enumerate() {
        assert_eq!(cube.sample(d).r(), face_red(k), "face {k}");
    }
}

#[test]
fn edges_blend_the_two_faces_and_stay_continuous() {
    let cube = flat_faces(8);
    // On the +X / +Z edge (x = z, z wins the tie): half of each face.
    let on_edge = cube.sample(dir(1.0, 0.1, 1.0)).r();
    let expect = 0.5 * (face_red(0) + face_red(4));
    assert!((on_edge - expect).abs() < 1e-6, "{on_edge} vs {expect}");
    // Just either side of the edge: nearly the same value (no seam).
    let a = cube.sample(dir(1.0, 0.1, 0.9999)).r();
    let b = cube.sample(dir(0.9999, 0.1, 1.0)).r();
    assert!((a - b).abs() < 1e-3, "{a} vs {b}");
    // Every edge of the cube behaves alike.
    for (d, faces) in [
        (dir(0.0, 1.0, 1.0), [2, 4]),
        (dir(-1.0, -1.0, 0.2), [1, 3]),
        (dir(0.3, -1.0, -1.0), [3, 5]),
        (dir(-1.0, 0.1, -1.0), [1, 5]),
    ] {
        let c = cube.sample(d).r();
        let expect = 0.5 * (face_red(faces[0]) + face_red(faces[1]));
        assert!((c - expect).abs() < 1e-6, "{d:?}: {c} vs {expect}");
    }
}

#[test]
fn corners_average_the_three_faces() {
    let cube = flat_faces(8);
    for (d, faces) in [
        (dir(1.0, 1.0, 1.0), [0, 2, 4]),
        (dir(-1.0, -1.0, -1.0), [1, 3, 5]),
        (dir(1.0, -1.0, -1.0), [0, 3, 5]),
    ] {
        let c = cube.sample(d).r();
        let expect = (face_red(faces[0]) + face_red(faces[1]) + face_red(faces[2])) / 3.0;
        assert!((c - expect).abs() < 1e-6, "{d:?}: {c} vs {expect}");
    }
}

#[test]
fn any_direction_samples_without_panicking() {
    let cube = flat_faces(3);
    let weird = [
        0.0,
        -0.0,
        1e-38,
        1e38,
        f32::MAX,
        f32::MIN_POSITIVE,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
    ];
    for x in weird {
        for y in weird {
            for z in weird {
                let c: Color<LinearRgba> = cube.sample(dir(x, y, z));
                // Opaque faces: alpha 1 up to the lerps' rounding.
                assert!((c.a() - 1.0).abs() < 1e-6, "({x}, {y}, {z}): {c:?}");
            }
        }
    }
}

#[test]
fn faces_are_validated_and_bounded() {
    let img = |w, h| Image::new(w, h, Color::<Srgba8>::TRANSPARENT).unwrap();
    let mut faces = CubeFace::ALL.map(|_| img(4, 4));
    faces[5] = img(8, 8);
    let err = CubeTexture::new(faces).unwrap_err();
    assert_eq!(
        err.to_string(),
        "cube face 5 is 8×8: the six faces of a cube map must be squares of one size (4×4, the first face's)"
    );
    let err = CubeTexture::new(CubeFace::ALL.map(|_| img(4, 3))).unwrap_err();
    assert!(err.to_string().starts_with("cube face 0 is 4×3"), "{err}");
    let big = MAX_CUBE_SIDE + 1;
    let err = CubeTexture::new(CubeFace::ALL.map(|_| img(big, 1))).unwrap_err();
    assert_eq!(
        err.to_string(),
        format!(
            "image size {big}×1 is too large: sides may be at most {MAX_CUBE_SIDE} pixels (MAX_CUBE_SIDE)"
        )
    );
}
