//! A positional light vs a directional light at the same (1.5, 1, 1), eye at (0, 0, 2).
//! Writes docs/gallery/light_positional.png and light_directional.png.
use examples::*;

fn main() {
    for (w, name) in [(1.0, "light_positional"), (0.0, "light_directional")] {
        let mut ctx = setup();
        light(&mut ctx, 0, [1.5, 1.0, 1.0, w], [1.0; 4], [1.0; 4]);
        material(
            &mut ctx,
            [0.2, 0.2, 0.2, 1.0],
            [0.8, 0.6, 0.2, 1.0],
            [1.0; 4],
            30.0,
        );
        Sphere::new(0.6, 60, 60).draw(&mut ctx);
        save(&mut ctx, name);
    }
}
