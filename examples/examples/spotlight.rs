//! A spotlight at (−2, 2, 2, 1), direction (0.55, −0.62, −0.66), exponent 107, cutoff 12°,
//! per vertex (Gouraud, 100×100 sphere) and per pixel (GL_PHONG_WIN).
//! Writes docs/gallery/spot_gouraud.png and spot_phong.png.
use examples::*;
use gl::*;

fn main() {
    for (mode, name) in [(GL_SMOOTH, "spot_gouraud"), (GL_PHONG_WIN, "spot_phong")] {
        let mut ctx = setup();
        ctx.shade_model(mode);
        light(&mut ctx, 0, [-2.0, 2.0, 2.0, 1.0], [1.0; 4], [1.0; 4]);
        ctx.light_fv(GL_LIGHT0, GL_SPOT_DIRECTION, &[0.55, -0.62, -0.66]);
        ctx.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 107.0);
        ctx.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 12.0);
        material(
            &mut ctx,
            [0.2, 0.2, 0.2, 1.0],
            [0.9, 0.9, 0.9, 1.0],
            [1.0; 4],
            30.0,
        );
        Sphere::new(0.6, 100, 100).draw(&mut ctx);
        save(&mut ctx, name);
    }
}
