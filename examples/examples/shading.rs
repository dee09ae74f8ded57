//! Flat vs Gouraud on a 10×10 and a 30×30 sphere, and per-pixel Phong (GL_PHONG_WIN) on the
//! 10×10 one. Writes docs/gallery/shade_{flat,gouraud}_{10,30}.png and shade_phong_10.png.
use examples::*;
use gl::*;

fn main() {
    for n in [10, 30] {
        for (mode, name) in [
            (GL_FLAT, "flat"),
            (GL_SMOOTH, "gouraud"),
            (GL_PHONG_WIN, "phong"),
        ] {
            if mode == GL_PHONG_WIN && n != 10 {
                continue;
            }
            let mut ctx = setup();
            ctx.shade_model(mode);
            light(&mut ctx, 0, [1.0, 1.0, 2.0, 0.0], [1.0; 4], [1.0; 4]);
            material(
                &mut ctx,
                [0.2, 0.2, 0.5, 1.0],
                [0.2, 0.35, 0.9, 1.0],
                [1.0; 4],
                40.0,
            );
            Sphere::new(0.6, n, n).draw(&mut ctx);
            save(&mut ctx, &format!("shade_{name}_{n}"));
        }
    }
}
