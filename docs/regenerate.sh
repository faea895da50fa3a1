#!/usr/bin/env bash
# Redraws the pictures under docs/ that the README embeds, from the fixtures,
# with the current build of gonio. Run from anywhere: `bash docs/regenerate.sh`.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
gonio=target/release/gonio
$gonio plot fixtures/wallwasher.ldt -o docs/wallwasher-polar.png
$gonio plot fixtures/wallwasher.ldt --kind cartesian -o docs/wallwasher-cartesian.png
$gonio plot fixtures/downlight.ies -o docs/downlight-polar.png
$gonio grid fixtures/wallwasher.ldt --height 2.5 --x=-3:3:61 --y=-3:3:61 \
    --plot docs/wallwasher-isolux.png > /dev/null
# One picture per plane of the scene: docs/workplane.png, docs/wall_north.png.
$gonio scene fixtures/office.toml --out-dir docs/ > /dev/null
# The first page of an indoor and an outdoor data sheet (needs pdftoppm).
$gonio report fixtures/downlight.ies -o target/report-indoor.pdf
$gonio report fixtures/streetlight.ies -o target/report-outdoor.pdf
pdftoppm -r 100 -png -f 1 -l 1 -singlefile target/report-indoor.pdf docs/report-indoor
pdftoppm -r 100 -png -f 1 -l 1 -singlefile target/report-outdoor.pdf docs/report-outdoor
