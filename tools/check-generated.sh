#!/usr/bin/env bash
# Regenerates every generated file in place and fails if any differs from the committed one:
# crates/gl/src/enums.rs (tools/gen_enums.py), crates/capi/gl_api.txt's generated columns,
# crates/capi/include/GL/gl.h and docs/api-coverage.md (tools/gen_capi_table.py). The C entry
# points themselves are generated at build time from gl_api.txt (crates/capi/codegen.rs);
# `cargo xtask entry-points` prints them.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 tools/gen_enums.py > crates/gl/src/enums.rs
python3 tools/gen_capi_table.py table
python3 tools/gen_capi_table.py header
python3 tools/gen_capi_table.py coverage
files=(crates/gl/src/enums.rs crates/capi/gl_api.txt crates/capi/include/GL/gl.h docs/api-coverage.md)
if ! git diff --exit-code --stat -- "${files[@]}"; then
    echo "generated files are stale: run tools/check-generated.sh and commit the result" >&2
    exit 1
fi
echo "generated files are fresh: ${files[*]}"
