// Copy the decoders three.js ships into service/static/decoders/ (part of `npm run build:web`).
// The page loads them from the service itself (no CDN): Draco meshes (KHR_draco_mesh_compression)
// and KTX2/Basis textures (KHR_texture_basisu) decode in web workers from these files; the meshopt
// decoder (EXT_meshopt_compression) is small and is bundled into app.js instead.
// The files are committed with app.js, so the service needs no node; tests/demo/test_bundle.py
// holds them equal to node_modules/three's.

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const libs = path.join(root, 'node_modules', 'three', 'examples', 'jsm', 'libs');
const out = path.join(root, 'service', 'static', 'decoders');

/** [source under three/examples/jsm/libs, destination under service/static/decoders]. */
export const DECODERS = [
  ['draco/gltf/draco_wasm_wrapper.js', 'draco/draco_wasm_wrapper.js'],
  ['draco/gltf/draco_decoder.wasm', 'draco/draco_decoder.wasm'],
  ['basis/basis_transcoder.js', 'basis/basis_transcoder.js'],
  ['basis/basis_transcoder.wasm', 'basis/basis_transcoder.wasm'],
];

for (const [src, dst] of DECODERS) {
  const to = path.join(out, dst);
  fs.mkdirSync(path.dirname(to), { recursive: true });
  fs.copyFileSync(path.join(libs, src), to);
}
const three = JSON.parse(fs.readFileSync(path.join(root, 'node_modules', 'three', 'package.json'), 'utf8')).version;
fs.writeFileSync(path.join(out, 'VERSION'), `three ${three}\n`);
