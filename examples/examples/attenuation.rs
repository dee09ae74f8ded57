//! Radial attenuation 1/(kc + kl·d + kq·d²) with kc = 1.5, kl = 0.75, kq = 0.4, against no
//! attenuation: four spheres at growing distance from a positional light on the left.
//! Writes docs/gallery/attenuation_off.png and attenuation.png.
use examples::*;
use gl::*;

fn main() {
    for (att, name) in [
        ([1.0, 0.0, 0.0], "attenuation_off"),
        ([1.5, 0.75, 0.4], "attenuation"),
    ] {
        let mut ctx = setup();
        light(
            &mut ctx,
            0,
            [-0.75, 0.25, 0.35, 1.0],
            [1.8, 1.8, 1.8, 1.0],
            [1.0; 4],
        );
        ctx.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, att[0]);
        ctx.light_f(GL_LIGHT0, GL_LINEAR_ATTENUATION, att[1]);
        ctx.light_f(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, att[2]);
        material(
            &mut ctx,
            [0.1, 0.1, 0.1, 1.0],
            [1.0, 1.0, 1.0, 1.0],
            [0.5; 4],
            20.0,
        );
        let sphere = Sphere::new(0.16, 40, 40);
        for x in [-0.54, -0.18, 0.18, 0.54] {
            ctx.push_matrix();
            ctx.translate_f(x, 0.0, 0.0);
            sphere.draw(&mut ctx);
            ctx.pop_matrix();
        }
        save(&mut ctx, name);
    }
}
