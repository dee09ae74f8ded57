// The C entry points generated from the declarative table `gl_api.txt` (one line per GL
// 1.0-1.5 function; columns documented in tools/gen_capi_table.py). Included by build.rs
// (which writes the code to OUT_DIR/gl_entries.rs) and by `cargo xtask entry-points`
// (which prints it).

use std::fmt::Write as _;

struct Param {
    ctype: String,
    name: String,
}

/// The Rust spelling of a C type from the table.
fn rust_type(c: &str) -> String {
    let c = c.trim();
    let (is_const, rest) = match c.strip_prefix("const ") {
        Some(r) => (true, r.trim()),
        None => (false, c),
    };
    let stars = rest.matches('*').count();
    let base = rest.replace('*', "").replace("const", "");
    let base = base.trim();
    let base = match base {
        "void" => "c_void",
        "GLintptr" => "isize",
        "GLsizeiptr" => "isize",
        b => b,
    };
    match stars {
        0 => base.to_string(),
        1 => format!("*{} {}", if is_const { "const" } else { "mut" }, base),
        // `const void *const *` and `void **`.
        _ if c.contains("*const *") => format!("*const *const {base}"),
        _ => format!("*mut *mut {base}"),
    }
}

fn parse_params(s: &str) -> Vec<Param> {
    if s.trim() == "void" {
        return Vec::new();
    }
    s.split(", ")
        .map(|p| {
            let p = p.trim();
            let split = p.rfind([' ', '*']).expect("parameter has a name");
            let name = p[split + 1..].to_string();
            let ctype = p[..split + 1].trim().to_string();
            let name = match name.as_str() {
                "type" | "ref" | "mod" | "box" => format!("{name}_"),
                _ => name,
            };
            Param { ctype, name }
        })
        .collect()
}

fn is_ptr(p: &Param) -> bool {
    p.ctype.contains('*')
}

/// The element type of a pointer parameter.
fn elem_type(p: &Param) -> String {
    rust_type(p.ctype.replace("const", "").replace('*', "").trim())
}

/// The numeric conversion `conv` applies to a scalar of C type `ctype`.
fn convert(expr: &str, ctype: &str, conv: &str) -> String {
    let integer = matches!(
        ctype,
        "GLbyte" | "GLshort" | "GLint" | "GLubyte" | "GLushort" | "GLuint"
    );
    match conv {
        "f32" if ctype != "GLenum" => format!("({expr}) as f32"),
        "unorm" | "snorm" if integer => format!("crate::entry::Norm::{conv}({expr})"),
        "unorm" | "snorm" if ctype == "GLdouble" => format!("({expr}) as f32"),
        _ => expr.to_string(),
    }
}

/// The Rust code of every entry point in `table` (the contents of gl_api.txt).
pub fn generate(table: &str) -> String {
    let mut code = String::new();
    let mut names = Vec::new();
    // Calls of every entry point with the same argument for every parameter (robustness test).
    let mut smoke = String::new();
    for (lineno, line) in table.lines().enumerate() {
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        assert!(
            f.len() >= 6,
            "gl_api.txt:{}: expected at least 6 columns",
            lineno + 1
        );
        let (name, ret, params, method, conv, status) = (f[0], f[1], f[2], f[3], f[4], f[5]);
        assert!(
            matches!(status, "implemented" | "partial" | "missing"),
            "gl_api.txt:{}: bad status {status}",
            lineno + 1
        );
        names.push(name.to_string());
        let ps = parse_params(params);
        let smoke_args: Vec<String> = ps
            .iter()
            .map(|p| {
                if is_ptr(p) {
                    "arg.ptr()".to_string()
                } else {
                    "arg.num()".to_string()
                }
            })
            .collect();
        writeln!(smoke, "    let _ = {name}({});", smoke_args.join(", ")).unwrap();
        let rret = rust_type(ret);
        let sig_params: Vec<String> = ps
            .iter()
            .map(|p| format!("{}: {}", p.name, rust_type(&p.ctype)))
            .collect();
        let ret_sig = if ret == "void" {
            String::new()
        } else {
            format!(" -> {rret}")
        };
        let rty = if ret == "void" {
            "()".to_string()
        } else {
            rret.clone()
        };
        writeln!(code, "/// `{ret} {name}({params})`: {status}.").unwrap();
        writeln!(code, "#[no_mangle]").unwrap();
        writeln!(
            code,
            "pub unsafe extern \"C\" fn {name}({}){ret_sig} {{",
            sig_params.join(", ")
        )
        .unwrap();
        if conv == "custom" {
            if status == "missing" {
                writeln!(code, "    crate::entry::missing::<{rty}>(\"{name}\")").unwrap();
            } else {
                let args: Vec<&str> = ps.iter().map(|p| p.name.as_str()).collect();
                // SAFETY: the custom body has the same contract as this entry point.
                writeln!(
                    code,
                    "    // SAFETY: same contract as the C entry point.\n    unsafe {{ crate::custom::{name}({}) }}",
                    args.join(", ")
                )
                .unwrap();
            }
            writeln!(code, "}}\n").unwrap();
            continue;
        }
        if status == "missing" {
            for p in &ps {
                writeln!(code, "    let _ = {};", p.name).unwrap();
            }
            writeln!(code, "    crate::entry::missing::<{rty}>(\"{name}\")\n}}\n").unwrap();
            continue;
        }
        assert!(
            conv != "ptr",
            "gl_api.txt:{}: {name} has unmarshallable pointers",
            lineno + 1
        );
        let mut body = String::new();
        let mut args = Vec::new();
        let mut outs = Vec::new();
        // `rect` / `rect:v2`: glRect* as the Begin(QUADS)/Vertex2f/End sequence (custom::rect).
        let rect = conv.starts_with("rect");
        let (kind, numconv) = match conv {
            "f32" | "unorm" | "snorm" => ("-", conv),
            "rect" => ("-", "f32"),
            "rect:v2" => ("v2", "f32"),
            k => (k, "-"),
        };
        for p in &ps {
            if !is_ptr(p) {
                args.push(convert(&p.name, &p.ctype, numconv));
                continue;
            }
            let t = elem_type(p);
            let n = &p.name;
            let count = |k: &str| -> String {
                match k {
                    "pname" => "gl::pname_count(pname) as usize".to_string(),
                    "n" => "n.max(0) as usize".to_string(),
                    k => k.to_string(),
                }
            };
            if let Some(k) = kind
                .strip_prefix("out:")
                .or_else(|| kind.strip_prefix("out"))
            {
                writeln!(
                    body,
                    "        // SAFETY: the caller's array holds the values the GL signature says.\n        let mut {n}_buf = unsafe {{ crate::entry::out_buf::<{t}>({n}, {}) }}?;",
                    count(k)
                )
                .unwrap();
                args.push(format!("&mut {n}_buf"));
                outs.push(n.clone());
            } else if let Some(k) = kind.strip_prefix('v').filter(|_| kind != "v1s") {
                let conv_elem = if numconv == "-" {
                    String::new()
                } else {
                    format!(
                        ".map(|x| {})",
                        convert(
                            "x",
                            p.ctype.replace("const", "").replace('*', "").trim(),
                            numconv
                        )
                    )
                };
                writeln!(
                    body,
                    "        let {n} = crate::entry::array::<{t}, {k}>({n})?{conv_elem};"
                )
                .unwrap();
                if rect {
                    args.push(format!("{n}[0]"));
                    args.push(format!("{n}[1]"));
                } else {
                    args.push(format!("&{n}"));
                }
            } else if kind == "v1s" {
                // A one-value vector form of a scalar method (glEdgeFlagv).
                writeln!(
                    body,
                    "        let {n} = crate::entry::array::<{t}, 1>({n})?[0];"
                )
                .unwrap();
                args.push(n.clone());
            } else if kind == "pname" || kind == "n" {
                writeln!(
                    body,
                    "        let {n} = crate::entry::slice_in::<{t}>({n}, {})?;",
                    count(kind)
                )
                .unwrap();
                args.push(format!("&{n}"));
            } else {
                panic!("gl_api.txt:{}: {name}: unknown conv {conv}", lineno + 1);
            }
        }
        writeln!(
            code,
            "    crate::entry::call::<{rty}, _>(\"{name}\", |cx| {{"
        )
        .unwrap();
        if !body.is_empty() {
            code.push_str(
                "        // SAFETY: pointer arguments are read or written only as far as the GL signature\n        // of this entry point allows (crate::entry's marshalling helpers check for null).\n",
            );
        }
        code.push_str(&body);
        if rect {
            writeln!(
                code,
                "        let r = crate::custom::rect(cx, {})?;",
                args.join(", ")
            )
            .unwrap();
        } else {
            writeln!(code, "        let g = cx.core()?;").unwrap();
            writeln!(code, "        let r = g.{method}({});", args.join(", ")).unwrap();
        }
        for n in &outs {
            writeln!(code, "        crate::entry::write_out({n}, &{n}_buf);").unwrap();
        }
        writeln!(code, "        Ok(crate::entry::IntoC::into_c(r))").unwrap();
        writeln!(code, "    }})\n}}\n").unwrap();
    }
    writeln!(
        code,
        "/// Every GL entry point of the table, by name (for OSMesaGetProcAddress)."
    )
    .unwrap();
    writeln!(
        code,
        "pub fn gl_proc_address(name: &[u8]) -> Option<*const c_void> {{"
    )
    .unwrap();
    writeln!(code, "    let p: *const c_void = match name {{").unwrap();
    for n in &names {
        writeln!(code, "        b\"{n}\" => {n} as *const c_void,").unwrap();
    }
    writeln!(
        code,
        "        _ => return None,\n    }};\n    Some(p)\n}}\n"
    )
    .unwrap();
    writeln!(
        code,
        "/// Calls every GL entry point with `arg` for each parameter (tests only).\n\
         /// # Safety\n/// Pointers from `arg` must be valid for whatever the calls read or write.\n\
         #[doc(hidden)]\npub unsafe fn call_every_entry_point(arg: &impl crate::entry::SmokeArg) {{"
    )
    .unwrap();
    code.push_str("    // SAFETY: the caller's contract.\n    unsafe {\n");
    code.push_str(&smoke);
    code.push_str("    }\n}\n\n");
    writeln!(code, "/// The names of all GL entry points in the table.").unwrap();
    writeln!(code, "pub const GL_ENTRY_POINTS: &[&str] = &[").unwrap();
    for n in &names {
        writeln!(code, "    \"{n}\",").unwrap();
    }
    writeln!(code, "];").unwrap();
    code
}
