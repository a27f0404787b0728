// Write a GLB the ways avatar pipelines do, with glTF Transform (the library behind the
// gltf-transform CLI, from npm): meshopt (EXT_meshopt_compression, as gltfpack writes), Draco
// (KHR_draco_mesh_compression) and KTX2/Basis textures (KHR_texture_basisu, ETC1S, encoded by
// the Basis Universal encoder in ktx2-encoder).
// Usage: node tests/demo/compress.mjs IN.glb OUT_DIR  -> OUT_DIR/{NAME}-{meshopt,draco,ktx2}.glb
// and prints {kind: path} as JSON.

import fs from 'node:fs';
import path from 'node:path';
import { NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { draco, meshopt } from '@gltf-transform/functions';
import draco3d from 'draco3dgltf';
import { MeshoptDecoder, MeshoptEncoder } from 'meshoptimizer';
import { ktx2 } from 'ktx2-encoder/gltf-transform';
import { PNG } from 'pngjs';

const [input, outDir] = process.argv.slice(2);
const io = new NodeIO()
  .registerExtensions(ALL_EXTENSIONS)
  .registerDependencies({
    'draco3d.encoder': await draco3d.createEncoderModule(),
    'draco3d.decoder': await draco3d.createDecoderModule(),
    'meshopt.encoder': MeshoptEncoder,
    'meshopt.decoder': MeshoptDecoder,
  });
await MeshoptEncoder.ready;

const decodePng = async (bytes) => {
  const png = PNG.sync.read(Buffer.from(bytes));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
};
const ways = {
  meshopt: meshopt({ encoder: MeshoptEncoder, level: 'medium' }),
  draco: draco(),
  ktx2: ktx2({ isUASTC: false, generateMipmap: true, imageDecoder: decodePng }),
};

const stem = path.basename(input).replace(/\.[^.]+$/, '');
const out = {};
for (const [kind, transform] of Object.entries(ways)) {
  const doc = await io.read(input);
  await doc.transform(transform);
  const to = path.join(outDir, `${stem}-${kind}.glb`);
  await io.write(to, doc);
  out[kind] = to;
}
process.stdout.write(JSON.stringify(out));
