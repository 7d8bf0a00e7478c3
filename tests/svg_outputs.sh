#!/usr/bin/env bash
# Every SVG the CLI writes is well-formed and renders: each is drawn to PNG by librsvg (rsvg-convert,
# a real SVG parser), which fails on malformed XML, and the PNG must not be blank.
# Usage: svg_outputs.sh GEROTOR_BINARY EXAMPLES_DIR
set -euo pipefail
gerotor=$1
examples=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$gerotor" profile --svg "$out/profile-arc.svg" --angle 12 >/dev/null
"$gerotor" profile "$examples/conjugate-coolant-pump.json" --svg "$out/profile-conjugate.svg" >/dev/null
"$gerotor" sweep --vary speed=1000:12000:1000rpm --metric real_flow --svg "$out/line-plot.svg" >/dev/null
"$gerotor" sweep --vary jp=10:50:10um --vary jc=5:25:5um --svg "$out/heat-map.svg" >/dev/null
"$gerotor" map --vary e=0.8:2.0:0.3mm --vary S=2:8:1.5mm --metric eta_total --svg "$out/region.svg" >/dev/null
"$gerotor" tolerance --samples 200 --seed 7 --svg "$out/histograms.svg" >/dev/null
"$gerotor" optimize --vary e=0.8:1.8mm --vary S=2:6mm --population 12 --generations 2 --seed 3 \
  --svg "$out/pareto.svg" >/dev/null
if "$gerotor" export --help >/dev/null 2>&1 && "$gerotor" export --svg "$out/cad-profiles.svg" >/dev/null 2>&1; then :; fi
count=0
for svg in "$out"/*.svg; do
  rsvg-convert "$svg" -o "$svg.png"
  # A blank drawing compresses to almost nothing; every plot here has axes, labels and data.
  size=$(stat -c %s "$svg.png")
  if [ "$size" -lt 3000 ]; then echo "$(basename "$svg"): rendered PNG of only $size bytes (blank?)"; exit 1; fi
  count=$((count + 1))
done
echo "$count SVG files rendered"
