#!/bin/sh
# Rebuilds dist/meshseg-viewer.js (vendored; the Rust build does not run this) from the pinned
# npm packages of package-lock.json: three.js and its OrbitControls, bundled with esbuild into
# one minified classic script (an IIFE) that pages opened from file:// can load.
set -eu
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
THREE=$(node -p 'JSON.parse(require("fs").readFileSync("node_modules/three/package.json")).version')
npx esbuild src/main.js --bundle --minify --format=iife --target=es2020 \
  --legal-comments=none \
  --banner:js="/* meshseg viewer: three.js ${THREE} (MIT, see LICENSE-three) with OrbitControls; built by build.sh from src/main.js */" \
  --outfile=dist/meshseg-viewer.js
cp node_modules/three/LICENSE LICENSE-three
ls -l dist/meshseg-viewer.js
