//! glDrawElements transforms and lights each element once and draws through an element list
//! (crates/gl/src/arrays.rs, `draw_indexed_cached`): an index range no longer than the index
//! list is processed whole, unused elements included; wider ranges get one slot per distinct
//! element. Either way the image must be that of the same triangles issued one vertex at a
//! time with glBegin/glEnd.

mod common;

use gl::*;

const W: usize = 64;

/// Element `i` of a grid of `cols` × `rows` points with a varying normal.
fn element(i: usize, cols: usize) -> ([f32; 3], [f32; 3]) {
    let (c, r) = ((i % cols) as f32, (i / cols) as f32);
    (
        [-0.9 + 0.3 * c, -0.9 + 0.3 * r, 0.1 * c - 0.2],
        [0.1 * c - 0.3, 0.4 - 0.1 * r, 1.0],
    )
}

/// The two triangles of cell (r, c) of a grid of `stride` elements a row, as
/// glBegin(GL_TRIANGLES) would issue them.
fn cell(stride: u32, r: u32, c: u32) -> [u32; 6] {
    let (a, b) = (r * stride + c, r * stride + c + 1);
    [a, b, a + stride, b, b + stride, a + stride]
}

/// [`cell`]'s triangles of columns 0..cols of rows `rows`, row by row.
fn cells(rows: std::ops::Range<u32>, cols: u32, stride: u32) -> Vec<u32> {
    rows.flat_map(|r| (0..cols).flat_map(move |c| cell(stride, r, c)))
        .collect()
}

fn lit_context() -> Context {
    let mut c = Context::new(W, W);
    c.clear_color(0.0, 0.0, 0.0, 0.0);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    c.enable(GL_DEPTH_TEST);
    c.enable(GL_LIGHTING);
    c.enable(GL_LIGHT0);
    c.enable(GL_LIGHT1);
    c.light_fv(GL_LIGHT0, GL_POSITION, &[0.3, 0.5, 1.0, 0.0]);
    c.light_fv(GL_LIGHT1, GL_POSITION, &[-1.0, 0.5, 2.0, 1.0]);
    c.light_fv(GL_LIGHT1, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    c.material_fv(GL_FRONT, GL_SPECULAR, &[0.5, 0.5, 0.5, 1.0]);
    c.material_f(GL_FRONT, GL_SHININESS, 20.0);
    c
}

fn pixels(c: &mut Context) -> Vec<u8> {
    common::read_rgba(c, W, W)
}

/// Draws `idx` (GL_TRIANGLES) over `n` elements both ways and compares; elements not in
/// `idx` get a NaN position (never drawn, so they must not matter).
fn compare(n: usize, cols: usize, idx: &[u32]) {
    let mut is_used = vec![false; n];
    for &i in idx {
        if let Some(u) = is_used.get_mut(i as usize) {
            *u = true;
        }
    }
    let used = |i: usize| is_used[i];
    let mut pos = Vec::new();
    let mut nrm = Vec::new();
    for i in 0..n {
        let (p, q) = element(i, cols);
        pos.extend(if used(i) { p } else { [f32::NAN; 3] });
        nrm.extend(q);
    }
    let with_arrays = || {
        let mut c = lit_context();
        c.enable_client_state(GL_VERTEX_ARRAY);
        c.enable_client_state(GL_NORMAL_ARRAY);
        c.vertex_pointer(3, GL_FLOAT, 0, ArraySource::from_f32(&pos));
        c.normal_pointer(GL_FLOAT, 0, ArraySource::from_f32(&nrm));
        c
    };
    // The indices read in place (aligned u32) and copied (the same bytes one to three bytes
    // past a multiple of four).
    let mut arrays = with_arrays();
    arrays.draw_elements_u32(GL_TRIANGLES, idx);
    assert_eq!(arrays.get_error(), GL_NO_ERROR);
    let mut bytes = vec![0u8; 3 + 4 * idx.len()];
    let off = (1..4)
        .find(|k| !(bytes.as_ptr() as usize + k).is_multiple_of(4))
        .expect("an unaligned offset");
    for (k, i) in idx.iter().enumerate() {
        bytes[off + 4 * k..off + 4 * k + 4].copy_from_slice(&i.to_ne_bytes());
    }
    let unaligned = &bytes[off..off + 4 * idx.len()];
    let mut copied = with_arrays();
    copied.draw_elements(
        GL_TRIANGLES,
        idx.len() as GLsizei,
        GL_UNSIGNED_INT,
        unaligned,
    );
    assert_eq!(copied.get_error(), GL_NO_ERROR);
    assert_eq!(
        pixels(&mut arrays),
        pixels(&mut copied),
        "in place and copied"
    );
    let mut immediate = lit_context();
    immediate.begin(GL_TRIANGLES);
    for &i in idx {
        let (p, q) = element(i as usize, cols);
        immediate.normal_3f(q[0], q[1], q[2]);
        immediate.vertex_3f(p[0], p[1], p[2]);
    }
    immediate.end();
    let (a, b) = (pixels(&mut arrays), pixels(&mut immediate));
    assert!(
        a.chunks(4).filter(|p| p[3] != 0).count() > 40,
        "something drawn"
    );
    assert_eq!(a, b);
}

#[test]
fn a_dense_range_with_unused_elements_draws_as_immediate_mode() {
    // 7 × 7 grid, every other cell: elements 3.. used, some in between not.
    let cols = 7;
    let mut idx = Vec::new();
    for r in 0..6u32 {
        for c in (r % 2..6).step_by(2) {
            idx.extend(cell(7, r, c));
        }
    }
    let (lo, hi) = (*idx.iter().min().unwrap(), *idx.iter().max().unwrap());
    assert!(((hi - lo) as usize) < idx.len(), "the whole-range path");
    assert!(
        (lo..=hi).any(|i| !idx.contains(&i)),
        "unused elements in the range"
    );
    compare(49, cols, &idx);
}

#[test]
fn dense_ranges_from_zero_and_from_later_elements_draw_as_immediate_mode() {
    // Whole-range path: slots are the indices themselves from element 0, or the index less
    // the least one.
    let cols = 7;
    for first_row in [0u32, 1, 2] {
        let idx = cells(first_row..6, 6, 7);
        let (lo, hi) = (*idx.iter().min().unwrap(), *idx.iter().max().unwrap());
        assert_eq!(lo, first_row * 7);
        assert!(((hi - lo) as usize) < idx.len(), "the whole-range path");
        compare(49, cols, &idx);
    }
}

#[test]
fn a_long_index_list_draws_as_immediate_mode() {
    // More than 2^18 indices: their range is found on the worker threads. The first row of
    // the 300 × 300 grid is not used, so the least index is 300.
    let cols = 300;
    let idx = cells(1..299, 299, 300);
    assert!(idx.len() >= 1 << 18);
    assert_eq!(idx.iter().min(), Some(&300));
    compare(300 * 300, cols, &idx);
}

#[test]
fn a_sparse_range_draws_as_immediate_mode() {
    // A few triangles over a wide range (one slot per distinct element).
    let cols = 7;
    let idx: Vec<u32> = vec![0, 1, 8, 40, 41, 47, 8, 1, 9, 47, 41, 48];
    let (lo, hi) = (*idx.iter().min().unwrap(), *idx.iter().max().unwrap());
    assert!(
        ((hi - lo) as usize) >= idx.len(),
        "the first-use table path"
    );
    compare(49, cols, &idx);
}

#[test]
fn an_index_beyond_the_arrays_is_invalid_operation_and_draws_nothing() {
    let cols = 7;
    let mut pos = Vec::new();
    let mut nrm = Vec::new();
    for i in 0..49 {
        let (p, q) = element(i, cols);
        pos.extend(p);
        nrm.extend(q);
    }
    // The normal array one element short: element 48 is beyond it.
    nrm.truncate(48 * 3);
    // Sparse index lists (first-use slots) and a dense one (the whole range).
    let mut dense: Vec<u32> = (0..6u32)
        .flat_map(|r| (0..6u32).flat_map(move |c| [r * 7 + c, r * 7 + c + 1, r * 7 + c + 7]))
        .collect();
    // A list of more than 2^18 indices (its range found on the worker threads) with the
    // element beyond the arrays in its first triangle only.
    let mut long = vec![47u32, 48, 41];
    while long.len() < 1 << 18 {
        long.extend_from_slice(&dense);
    }
    dense.extend([47, 48, 41]);
    assert!(dense.len() > 48);
    for idx in [
        vec![0u32, 1, 8, 40, 47, 48],
        vec![0, 1, 8, 8, 1, 9, 47, 48, 41],
        dense,
        long,
    ] {
        let mut c = lit_context();
        c.enable_client_state(GL_VERTEX_ARRAY);
        c.enable_client_state(GL_NORMAL_ARRAY);
        c.vertex_pointer(3, GL_FLOAT, 0, ArraySource::from_f32(&pos));
        c.normal_pointer(GL_FLOAT, 0, ArraySource::from_f32(&nrm));
        c.draw_elements_u32(GL_TRIANGLES, &idx);
        assert_eq!(c.get_error(), GL_INVALID_OPERATION);
        assert!(pixels(&mut c).chunks(4).all(|p| p[3] == 0), "nothing drawn");
    }
}

#[test]
fn interleaved_float_arrays_of_two_and_four_components_draw_as_immediate_mode() {
    // Positions of 2 and 4 floats with the normal in the same interleaved buffer (strides
    // above the element size), and normals from the current normal when the normal array is
    // off: the float-array fetch's layouts, against glBegin/glEnd.
    let cols = 7;
    let idx = cells(0..6, 6, 7);
    for (size, normals) in [(2usize, true), (4, true), (3, false)] {
        // Element: position (size floats, w = 1.5 for four), then the normal; one float of
        // padding.
        let stride = size + 3 + 1;
        let mut data = Vec::new();
        for i in 0..49 {
            let (p, q) = element(i, cols);
            let pos = [p[0], p[1], p[2], 1.5];
            data.extend(&pos[..size]);
            data.extend(q);
            data.push(f32::NAN);
        }
        let mut arrays = lit_context();
        arrays.normal_3f(0.2, -0.3, 0.9);
        arrays.enable_client_state(GL_VERTEX_ARRAY);
        arrays.vertex_pointer(
            size as i32,
            GL_FLOAT,
            4 * stride as i32,
            ArraySource::from_f32(&data),
        );
        if normals {
            arrays.enable_client_state(GL_NORMAL_ARRAY);
            arrays.normal_pointer(
                GL_FLOAT,
                4 * stride as i32,
                ArraySource::from_f32(&data[size..]),
            );
        }
        arrays.draw_elements_u32(GL_TRIANGLES, &idx);
        assert_eq!(arrays.get_error(), GL_NO_ERROR);
        let mut immediate = lit_context();
        immediate.normal_3f(0.2, -0.3, 0.9);
        immediate.begin(GL_TRIANGLES);
        for &i in &idx {
            let (p, q) = element(i as usize, cols);
            if normals {
                immediate.normal_3f(q[0], q[1], q[2]);
            }
            match size {
                2 => immediate.vertex_2f(p[0], p[1]),
                3 => immediate.vertex_3f(p[0], p[1], p[2]),
                _ => immediate.vertex_4f(p[0], p[1], p[2], 1.5),
            }
        }
        immediate.end();
        let (a, b) = (pixels(&mut arrays), pixels(&mut immediate));
        assert!(
            a.chunks(4).filter(|p| p[3] != 0).count() > 40,
            "something drawn (size {size})"
        );
        assert_eq!(a, b, "size {size}, normal array {normals}");
    }
}

/// A `cols` × `cols` grid of elements reaching past the view volume's sides, as GL_TRIANGLES
/// indices (two per cell), with flat shading and the given provoking vertex, drawn with
/// glDrawElements or issued one vertex at a time.
fn flat_grid(cols: usize, provoking: GLenum, elements: bool) -> Vec<u8> {
    let at = |i: usize| {
        let (c, r) = ((i % cols) as f32, (i / cols) as f32);
        let (x, y) = (
            -1.2 + 2.4 * c / (cols - 1) as f32,
            -1.1 + 2.2 * r / (cols - 1) as f32,
        );
        ([x, y, 0.3 * (4.0 * x).sin() * y], [x, 0.5 * y, 1.0])
    };
    let idx = cells(0..cols as u32 - 1, cols as u32 - 1, cols as u32);
    let mut ctx = lit_context();
    ctx.shade_model(GL_FLAT);
    ctx.provoking_vertex(provoking);
    if elements {
        let (pos, nrm): (Vec<_>, Vec<_>) = (0..cols * cols).map(at).unzip();
        let (pos, nrm) = (pos.concat(), nrm.concat());
        ctx.enable_client_state(GL_VERTEX_ARRAY);
        ctx.enable_client_state(GL_NORMAL_ARRAY);
        ctx.vertex_pointer(3, GL_FLOAT, 0, ArraySource::from_f32(&pos));
        ctx.normal_pointer(GL_FLOAT, 0, ArraySource::from_f32(&nrm));
        ctx.draw_elements_u32(GL_TRIANGLES, &idx);
    } else {
        ctx.begin(GL_TRIANGLES);
        for &i in &idx {
            let (p, n) = at(i as usize);
            ctx.normal_3f(n[0], n[1], n[2]);
            ctx.vertex_3f(p[0], p[1], p[2]);
        }
        ctx.end();
    }
    assert_eq!(ctx.get_error(), GL_NO_ERROR);
    pixels(&mut ctx)
}

#[test]
fn many_flat_triangles_draw_as_immediate_mode_with_either_provoking_vertex() {
    // 40 × 40 elements: 3042 triangles, enough for the rasterizing threads to read them from
    // the element list; some cross the clip planes.
    for provoking in [GL_LAST_VERTEX_CONVENTION, GL_FIRST_VERTEX_CONVENTION] {
        let a = flat_grid(40, provoking, true);
        let b = flat_grid(40, provoking, false);
        assert!(a.chunks(4).filter(|p| p[3] != 0).count() > W * W / 2);
        assert_eq!(a, b, "provoking {provoking:#x}");
    }
    assert_ne!(
        flat_grid(40, GL_LAST_VERTEX_CONVENTION, true),
        flat_grid(40, GL_FIRST_VERTEX_CONVENTION, true),
        "the provoking vertex shows"
    );
}
