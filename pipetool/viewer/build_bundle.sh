#!/usr/bin/env bash
# Rebuilds three.bundle.min.js: three.js 0.187.0 (MIT, licence in THREE-LICENSE) with its OrbitControls and
# GLTFLoader, bundled by esbuild into one classic script that sets globalThis.PIPETOOL_THREE = {THREE,
# OrbitControls, GLTFLoader}, so that an HTML file can inline it and work from file:// with no request to any
# host (GLTFLoader.parse reads the embedded GLB; its load(), which fetches, is never called).
# For the HTML view (`pipetool render --out view.html`, pipetool/viewer/). Needs node and npm.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
npm install --silent --no-audit --no-fund three@0.187.0 esbuild@0.25.12
cat > entry.js <<'JS'
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
globalThis.PIPETOOL_THREE = { THREE, OrbitControls, GLTFLoader };
JS
node_modules/.bin/esbuild entry.js --bundle --minify --format=iife --legal-comments=none --target=es2020 \
  --outfile="$here/three.bundle.min.js"
cp node_modules/three/LICENSE "$here/THREE-LICENSE"
