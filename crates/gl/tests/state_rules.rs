//! State rules of mesa-behaviour.md §2: defaults, glLight transforms, error codes, integer
//! forms. Expected values are the ones the reference records from Mesa 22.3.6 (probes/exp_state.c,
//! exp_material.c) or the GL 2.1 spec's tables.

use gl::*;

fn ctx() -> Context {
    Context::new(16, 16)
}

fn light4(c: &mut Context, light: GLenum, pname: GLenum) -> [f32; 4] {
    let mut v = [f32::NAN; 4];
    c.get_light_fv(light, pname, &mut v);
    v
}

fn mat4(c: &mut Context, face: GLenum, pname: GLenum) -> [f32; 4] {
    let mut v = [f32::NAN; 4];
    c.get_material_fv(face, pname, &mut v);
    v
}

#[test]
fn light_defaults_match_table_6_10() {
    let mut c = ctx();
    for i in 0..8 {
        let l = GL_LIGHT0 + i;
        assert_eq!(light4(&mut c, l, GL_AMBIENT), [0.0, 0.0, 0.0, 1.0]);
        let on = if i == 0 {
            [1.0; 4]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        assert_eq!(light4(&mut c, l, GL_DIFFUSE), on);
        assert_eq!(light4(&mut c, l, GL_SPECULAR), on);
        assert_eq!(light4(&mut c, l, GL_POSITION), [0.0, 0.0, 1.0, 0.0]);
        let mut d = [0.0; 3];
        c.get_light_fv(l, GL_SPOT_DIRECTION, &mut d);
        assert_eq!(d, [0.0, 0.0, -1.0]);
        for (p, v) in [
            (GL_SPOT_EXPONENT, 0.0),
            (GL_SPOT_CUTOFF, 180.0),
            (GL_CONSTANT_ATTENUATION, 1.0),
            (GL_LINEAR_ATTENUATION, 0.0),
            (GL_QUADRATIC_ATTENUATION, 0.0),
        ] {
            let mut s = [f32::NAN];
            c.get_light_fv(l, p, &mut s);
            assert_eq!(s[0], v);
        }
        assert_eq!(c.is_enabled(l), GL_FALSE);
    }
    assert_eq!(c.get_error(), GL_NO_ERROR);
}

#[test]
fn material_and_model_defaults() {
    let mut c = ctx();
    for face in [GL_FRONT, GL_BACK] {
        assert_eq!(mat4(&mut c, face, GL_AMBIENT), [0.2, 0.2, 0.2, 1.0]);
        assert_eq!(mat4(&mut c, face, GL_DIFFUSE), [0.8, 0.8, 0.8, 1.0]);
        assert_eq!(mat4(&mut c, face, GL_SPECULAR), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(mat4(&mut c, face, GL_EMISSION), [0.0, 0.0, 0.0, 1.0]);
        let mut s = [f32::NAN];
        c.get_material_fv(face, GL_SHININESS, &mut s);
        assert_eq!(s[0], 0.0);
    }
    let mut v = [0.0f32; 4];
    c.get_floatv(GL_LIGHT_MODEL_AMBIENT, &mut v);
    assert_eq!(v, [0.2, 0.2, 0.2, 1.0]);
    let mut i = [0i32; 4];
    c.get_integerv(GL_LIGHT_MODEL_COLOR_CONTROL, &mut i);
    assert_eq!(i[0] as GLenum, GL_SINGLE_COLOR);
    c.get_integerv(GL_SHADE_MODEL, &mut i);
    assert_eq!(i[0] as GLenum, GL_SMOOTH);
    c.get_integerv(GL_PROVOKING_VERTEX, &mut i);
    assert_eq!(i[0] as GLenum, GL_LAST_VERTEX_CONVENTION);
    c.get_integerv(GL_MAX_LIGHTS, &mut i);
    assert_eq!(i[0], 8);
    c.get_floatv(GL_CURRENT_COLOR, &mut v);
    assert_eq!(v, [1.0; 4]);
    let mut n = [0.0f32; 3];
    c.get_floatv(GL_CURRENT_NORMAL, &mut n);
    assert_eq!(n, [0.0, 0.0, 1.0]);
    let mut b = [9u8; 1];
    for p in [
        GL_LIGHT_MODEL_LOCAL_VIEWER,
        GL_LIGHT_MODEL_TWO_SIDE,
        GL_LIGHTING,
        GL_NORMALIZE,
    ] {
        c.get_booleanv(p, &mut b);
        assert_eq!(b[0], GL_FALSE);
    }
    c.get_integerv(GL_VIEWPORT, &mut i);
    assert_eq!(i, [0, 0, 16, 16]);
    assert_eq!(c.get_error(), GL_NO_ERROR);
}

#[test]
fn position_is_transformed_by_the_modelview_at_the_call() {
    // mesa-behaviour.md §2: T(1,2,3)·S(2): (1,1,1,1)→(3,4,5,1); (1,0,0,2)→(4,4,6,2); (0,0,2,0)→(0,0,4,0).
    let mut c = ctx();
    c.translate_f(1.0, 2.0, 3.0);
    c.scale_f(2.0, 2.0, 2.0);
    for (p, want) in [
        ([1.0, 1.0, 1.0, 1.0], [3.0, 4.0, 5.0, 1.0]),
        ([1.0, 0.0, 0.0, 2.0], [4.0, 4.0, 6.0, 2.0]),
        ([0.0, 0.0, 2.0, 0.0], [0.0, 0.0, 4.0, 0.0]),
    ] {
        c.light_fv(GL_LIGHT1, GL_POSITION, &p);
        assert_eq!(light4(&mut c, GL_LIGHT1, GL_POSITION), want);
    }
    // Later modelview changes leave the stored position alone.
    c.load_identity();
    assert_eq!(light4(&mut c, GL_LIGHT1, GL_POSITION), [0.0, 0.0, 4.0, 0.0]);
}

#[test]
fn spot_direction_uses_the_upper_3x3_and_stays_unnormalized() {
    // mesa-behaviour.md §2: S(2): (0,0,-1)→(0,0,-2); RotY(90): →(-1,0,4.37e-8).
    let mut c = ctx();
    c.scale_f(2.0, 2.0, 2.0);
    c.translate_f(5.0, 6.0, 7.0);
    c.light_fv(GL_LIGHT0, GL_SPOT_DIRECTION, &[0.0, 0.0, -1.0]);
    let mut d = [0.0f32; 3];
    c.get_light_fv(GL_LIGHT0, GL_SPOT_DIRECTION, &mut d);
    assert_eq!(d, [0.0, 0.0, -2.0]);
    c.load_identity();
    c.rotate_f(90.0, 0.0, 1.0, 0.0);
    c.light_fv(GL_LIGHT0, GL_SPOT_DIRECTION, &[0.0, 0.0, -1.0]);
    c.get_light_fv(GL_LIGHT0, GL_SPOT_DIRECTION, &mut d);
    assert_eq!(d[0], -1.0);
    assert_eq!(d[1], 0.0);
    assert!((d[2] - 4.37e-8).abs() < 1e-9, "{d:?}");
}

#[test]
fn lighting_error_codes() {
    // mesa-behaviour.md §2 error table.
    let mut c = ctx();
    type Call = Box<dyn Fn(&mut Context)>;
    let cases: Vec<(Call, GLenum)> = vec![
        (
            Box::new(|c| c.light_f(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0)),
            GL_INVALID_ENUM,
        ),
        (Box::new(|c| c.enable(GL_LIGHT0 + 8)), GL_INVALID_ENUM),
        (
            Box::new(|c| c.get_light_fv(GL_LIGHT0 + 8, GL_AMBIENT, &mut [0.0; 4])),
            GL_INVALID_ENUM,
        ),
        (
            Box::new(|c| c.light_f(GL_LIGHT0, GL_SHININESS, 1.0)),
            GL_INVALID_ENUM,
        ),
        (
            Box::new(|c| c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, -1.0)),
            GL_INVALID_VALUE,
        ),
        (
            Box::new(|c| c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 91.0)),
            GL_INVALID_VALUE,
        ),
        (
            Box::new(|c| c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 179.0)),
            GL_INVALID_VALUE,
        ),
        (
            Box::new(|c| c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 129.0)),
            GL_INVALID_VALUE,
        ),
        (
            Box::new(|c| c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, -0.5)),
            GL_INVALID_VALUE,
        ),
        (
            Box::new(|c| c.light_f(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1.0)),
            GL_INVALID_VALUE,
        ),
        (
            Box::new(|c| c.light_f(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1.0)),
            GL_INVALID_VALUE,
        ),
        (
            Box::new(|c| c.light_f(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -1.0)),
            GL_INVALID_VALUE,
        ),
        (
            Box::new(|c| c.material_f(GL_FRONT, GL_SHININESS, 129.0)),
            GL_INVALID_VALUE,
        ),
        (
            Box::new(|c| c.material_f(GL_LEFT, GL_SHININESS, 1.0)),
            GL_INVALID_ENUM,
        ),
        (
            Box::new(|c| c.get_material_fv(GL_FRONT_AND_BACK, GL_AMBIENT, &mut [0.0; 4])),
            GL_INVALID_ENUM,
        ),
        (
            Box::new(|c| c.light_model_f(GL_LIGHT_MODEL_COLOR_CONTROL, 0.0)),
            GL_INVALID_ENUM,
        ),
        (
            Box::new(|c| c.light_model_f(GL_SHININESS, 0.0)),
            GL_INVALID_ENUM,
        ),
        (Box::new(|c| c.shade_model(GL_LINE)), GL_INVALID_ENUM),
        (Box::new(|c| c.front_face(GL_FRONT)), GL_INVALID_ENUM),
        (Box::new(|c| c.cull_face(GL_CCW)), GL_INVALID_ENUM),
        (
            Box::new(|c| c.color_material(GL_FRONT, GL_SHININESS)),
            GL_INVALID_ENUM,
        ),
        (Box::new(|c| c.pop_matrix()), GL_STACK_UNDERFLOW),
    ];
    for (i, (f, want)) in cases.iter().enumerate() {
        f(&mut c);
        assert_eq!(c.get_error(), *want, "case {i}");
        assert_eq!(c.get_error(), GL_NO_ERROR, "case {i}: error not cleared");
    }
    // Shininess outside [0,128] is not stored.
    let mut s = [0.0f32];
    c.get_material_fv(GL_FRONT, GL_SHININESS, &mut s);
    assert_eq!(s[0], 0.0);
}

#[test]
fn calls_inside_begin_end() {
    let mut c = ctx();
    c.begin(GL_TRIANGLES);
    c.light_f(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0);
    // First error kept (sticky); later ones do not replace it.
    c.light_f(GL_LIGHT0 + 9, GL_SPOT_EXPONENT, 2.0);
    c.material_f(GL_FRONT, GL_SHININESS, 10.0); // legal inside Begin/End
    c.end();
    assert_eq!(c.get_error(), GL_INVALID_OPERATION);
    assert_eq!(c.get_error(), GL_NO_ERROR);
    let mut s = [0.0f32];
    c.get_light_fv(GL_LIGHT0, GL_SPOT_EXPONENT, &mut s);
    assert_eq!(s[0], 0.0);
    c.get_material_fv(GL_FRONT, GL_SHININESS, &mut s);
    assert_eq!(s[0], 10.0);
    // glEnd without glBegin, nested glBegin.
    c.end();
    assert_eq!(c.get_error(), GL_INVALID_OPERATION);
    c.begin(GL_POINTS);
    c.begin(GL_POINTS);
    // glGetError inside Begin/End is itself an error and returns 0 (Mesa).
    assert_eq!(c.get_error(), GL_NO_ERROR);
    c.end();
    assert_eq!(c.get_error(), GL_INVALID_OPERATION);
    c.begin(GL_POLYGON + 1);
    assert_eq!(c.get_error(), GL_INVALID_ENUM);
}

#[test]
fn matrix_stack_limits() {
    // mesa-behaviour.md §2: max depth 32; the 32nd push overflows. Projection is 32 deep too
    // in Mesa 22.3.6 (glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH) = 32).
    let mut c = ctx();
    for _ in 0..31 {
        c.push_matrix();
    }
    assert_eq!(c.get_error(), GL_NO_ERROR);
    c.push_matrix();
    assert_eq!(c.get_error(), GL_STACK_OVERFLOW);
    let mut d = [0];
    c.get_integerv(GL_MODELVIEW_STACK_DEPTH, &mut d);
    assert_eq!(d[0], 32);
    c.get_integerv(GL_MAX_PROJECTION_STACK_DEPTH, &mut d);
    assert_eq!(d[0], 32);
    c.matrix_mode(GL_COLOR);
    assert_eq!(c.get_error(), GL_INVALID_ENUM);
    c.matrix_mode(GL_PROJECTION);
    c.pop_matrix();
    assert_eq!(c.get_error(), GL_STACK_UNDERFLOW);
    c.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0);
    assert_eq!(c.get_error(), GL_INVALID_VALUE);
    c.ortho(1.0, 1.0, -1.0, 1.0, 0.0, 10.0);
    assert_eq!(c.get_error(), GL_INVALID_VALUE);
}

#[test]
fn silently_accepted_calls() {
    // mesa-behaviour.md §2: scalar forms with vector pnames set (v,0,0,0); COLOR_INDEXES ok.
    let mut c = ctx();
    c.light_f(GL_LIGHT2, GL_AMBIENT, 0.5);
    assert_eq!(c.get_error(), GL_NO_ERROR);
    assert_eq!(light4(&mut c, GL_LIGHT2, GL_AMBIENT), [0.5, 0.0, 0.0, 0.0]);
    c.material_f(GL_FRONT, GL_EMISSION, 0.25);
    c.material_fv(GL_FRONT, GL_COLOR_INDEXES, &[1.0, 2.0, 3.0]);
    assert_eq!(c.get_error(), GL_NO_ERROR);
    assert_eq!(mat4(&mut c, GL_FRONT, GL_EMISSION), [0.25, 0.0, 0.0, 0.0]);
    c.light_model_f(GL_LIGHT_MODEL_AMBIENT, 0.5);
    assert_eq!(c.get_error(), GL_NO_ERROR);
    c.light_model_f(GL_LIGHT_MODEL_TWO_SIDE, 0.3);
    let mut b = [0u8];
    c.get_booleanv(GL_LIGHT_MODEL_TWO_SIDE, &mut b);
    assert_eq!(b[0], GL_TRUE);
}

#[test]
fn integer_forms_convert_as_mesa() {
    // mesa-behaviour.md §2: INT_MAX→1, 2^30→0.5, 0→2.33e-10, −INT_MAX→−1; shininess lroundf.
    let mut c = ctx();
    c.light_iv(GL_LIGHT0, GL_AMBIENT, &[i32::MAX, 1 << 30, 0, -i32::MAX]);
    let a = light4(&mut c, GL_LIGHT0, GL_AMBIENT);
    assert_eq!(a[0], 1.0);
    assert!((a[1] - 0.5).abs() < 1e-7);
    assert!((a[2] - 2.33e-10).abs() < 1e-12);
    assert_eq!(a[3], -1.0);
    c.light_iv(GL_LIGHT0, GL_POSITION, &[1, 2, 3, 1]);
    assert_eq!(light4(&mut c, GL_LIGHT0, GL_POSITION), [1.0, 2.0, 3.0, 1.0]);
    c.material_f(GL_FRONT, GL_SHININESS, 10.6);
    let mut s = [0i32; 4];
    c.get_material_iv(GL_FRONT, GL_SHININESS, &mut s);
    assert_eq!(s[0], 11);
    c.light_f(GL_LIGHT0, GL_SPOT_CUTOFF, 45.7);
    c.get_light_iv(GL_LIGHT0, GL_SPOT_CUTOFF, &mut s);
    assert_eq!(s[0], 45);
    c.get_light_iv(GL_LIGHT0, GL_DIFFUSE, &mut s);
    assert_eq!(s, [i32::MAX; 4]);
    // glGetIntegerv of colours: 0.5 → 1073741823, depth range 0.25 → 536870911 (Mesa 22.3.6).
    c.color_4f(0.5, 0.5, 0.5, 0.5);
    c.get_integerv(GL_CURRENT_COLOR, &mut s);
    assert_eq!(s[0], 1073741823);
    c.depth_range(0.25, 0.5);
    let mut dr = [0i32; 2];
    c.get_integerv(GL_DEPTH_RANGE, &mut dr);
    assert_eq!(dr, [536870911, 1073741823]);
    c.point_size(2.7);
    c.get_integerv(GL_POINT_SIZE, &mut s);
    assert_eq!(s[0], 3);
}

#[test]
fn normals_and_colours_from_integers() {
    // mesa-behaviour.md §3: glNormal3b(0) gives 1/255; glColor4b(64) gives 0.50588.
    let mut c = ctx();
    c.normal_3b(0, 127, -128);
    let mut n = [0.0f32; 3];
    c.get_floatv(GL_CURRENT_NORMAL, &mut n);
    assert_eq!(n, [1.0 / 255.0, 1.0, -1.0]);
    c.color_4b(64, 0, 127, -128);
    let mut col = [0.0f32; 4];
    c.get_floatv(GL_CURRENT_COLOR, &mut col);
    assert!((col[0] - 0.50588).abs() < 1e-5);
    assert_eq!(col[2], 1.0);
    c.color_4ub(255, 0, 128, 1);
    c.get_floatv(GL_CURRENT_COLOR, &mut col);
    assert_eq!(col, [1.0, 0.0, 128.0 / 255.0, 1.0 / 255.0]);
}

#[test]
fn colour_material_call_order() {
    // probes/exp_colormat2.c on Mesa 22.3.6: a pending glMaterial overrides the colour that
    // glEnable(GL_COLOR_MATERIAL) copied; a glGet flushes it first.
    let mut c = ctx();
    c.material_fv(GL_FRONT_AND_BACK, GL_DIFFUSE, &[0.8, 0.8, 0.8, 1.0]);
    c.color_3f(1.0, 0.0, 0.0);
    c.enable(GL_COLOR_MATERIAL);
    assert_eq!(mat4(&mut c, GL_FRONT, GL_DIFFUSE), [0.8, 0.8, 0.8, 1.0]);
    assert_eq!(mat4(&mut c, GL_FRONT, GL_AMBIENT), [1.0, 0.0, 0.0, 1.0]);

    let mut c = ctx();
    c.material_fv(GL_FRONT_AND_BACK, GL_DIFFUSE, &[0.8, 0.8, 0.8, 1.0]);
    c.color_3f(1.0, 0.0, 0.0);
    c.get_floatv(GL_CURRENT_COLOR, &mut [0.0; 4]);
    c.color_material(GL_FRONT_AND_BACK, GL_DIFFUSE);
    c.enable(GL_COLOR_MATERIAL);
    assert_eq!(mat4(&mut c, GL_FRONT, GL_DIFFUSE), [1.0, 0.0, 0.0, 1.0]);

    let mut c = ctx();
    c.material_fv(GL_FRONT_AND_BACK, GL_DIFFUSE, &[0.8, 0.8, 0.8, 1.0]);
    c.enable(GL_COLOR_MATERIAL);
    c.color_3f(1.0, 0.0, 0.0);
    c.disable(GL_COLOR_MATERIAL);
    assert_eq!(mat4(&mut c, GL_FRONT, GL_DIFFUSE), [1.0, 0.0, 0.0, 1.0]);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let mut c = ctx();
    c.viewport(0, 0, -1, 4);
    assert_eq!(c.get_error(), GL_INVALID_VALUE);
    c.point_size(0.0);
    assert_eq!(c.get_error(), GL_INVALID_VALUE);
    c.line_width(-1.0);
    assert_eq!(c.get_error(), GL_INVALID_VALUE);
    c.clear(0x1);
    assert_eq!(c.get_error(), GL_INVALID_VALUE);
    c.depth_func(GL_LESS + 100);
    assert_eq!(c.get_error(), GL_INVALID_ENUM);
    c.enable(0x1234);
    assert_eq!(c.get_error(), GL_INVALID_ENUM);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[1.0]);
    assert_eq!(c.get_error(), GL_INVALID_VALUE);
    c.draw_arrays(GL_TRIANGLES, 0, -1);
    assert_eq!(c.get_error(), GL_INVALID_VALUE);
    c.draw_elements(GL_TRIANGLES, 3, GL_FLOAT, &[0; 12]);
    assert_eq!(c.get_error(), GL_INVALID_ENUM);
    let mut out = [0u8; 4];
    c.read_pixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, &mut out);
    assert_eq!(c.get_error(), GL_INVALID_VALUE, "buffer too small");
    c.read_pixels(0, 0, 1, 1, GL_RGBA, GL_DOUBLE, &mut [0u8; 64]);
    assert_eq!(c.get_error(), GL_INVALID_ENUM);
    // Zero-size viewport, NaN and enormous vertices: a clean no-draw.
    c.viewport(0, 0, 0, 0);
    c.begin(GL_TRIANGLES);
    c.vertex_2f(0.0, 0.0);
    c.vertex_2f(1.0, 0.0);
    c.vertex_2f(0.0, 1.0);
    c.end();
    c.viewport(0, 0, 16, 16);
    c.begin(GL_TRIANGLES);
    c.vertex_2f(f32::NAN, 0.0);
    c.vertex_2f(1.0, f32::INFINITY);
    c.vertex_2f(0.0, 1.0);
    c.vertex_3f(-1e30, -1e30, 0.0);
    c.vertex_3f(1e30, -1e30, 0.0);
    c.vertex_3f(0.0, 1e30, 0.0);
    c.end();
    assert_eq!(c.get_error(), GL_NO_ERROR);
}
