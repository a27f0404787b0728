// Loading a GLB or VRM as people export them: meshopt (EXT_meshopt_compression) and Draco
// (KHR_draco_mesh_compression) meshes, KTX2/Basis textures (KHR_texture_basisu), with the decoders
// three.js ships, served by the service from decoders/ (web/copy-decoders.mjs copies them).

import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { KTX2Loader } from 'three/addons/loaders/KTX2Loader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
import { VRMLoaderPlugin } from '@pixiv/three-vrm';

const DECODERS = typeof document === 'undefined' ? 'decoders/' : new URL('decoders/', document.baseURI).href;

let draco = null;
let ktx2 = null;

/** One Draco decoder (a pool of workers) for the page, made on first use. */
function dracoLoader() {
  if (!draco) draco = new DRACOLoader().setDecoderPath(`${DECODERS}draco/`);
  return draco;
}

/** One KTX2/Basis transcoder for the page; it needs a renderer to know the GPU's formats. */
function ktx2Loader(renderer) {
  if (!ktx2) ktx2 = new KTX2Loader().setTranscoderPath(`${DECODERS}basis/`).detectSupport(renderer);
  return ktx2;
}

/**
 * Parse a GLB. `renderer` (for KTX2 textures) and `vrm` (read VRM extensions) are optional.
 * Returns three's gltf object; a VRM's expression manager is in gltf.userData.
 */
export function parseGLB(bytes, { renderer = null, vrm = false } = {}) {
  const loader = new GLTFLoader();
  loader.setMeshoptDecoder(MeshoptDecoder);
  loader.setDRACOLoader(dracoLoader());
  if (renderer) loader.setKTX2Loader(ktx2Loader(renderer));
  if (vrm) loader.register((parser) => new VRMLoaderPlugin(parser));
  return new Promise((resolve, reject) => {
    loader.parse(bytes, '', resolve, (e) => {
      let why = e.message ?? String(e);
      if (!renderer && /KTX2/i.test(why)) why += ' (KTX2 textures need WebGL, which this browser could not start)';
      reject(new Error(`not a readable glTF binary: ${why}`));
    });
  });
}

/** Which compression and texture extensions a parsed glTF uses (for the page to say so). */
export function extensionsOf(gltf) {
  const used = (gltf.parser && gltf.parser.json.extensionsUsed) || [];
  return used.filter((e) => /meshopt|draco|basisu|texture_webp|mesh_quantization|VRM/i.test(e));
}

/** Meshes of `root` that carry morph targets. */
export function morphMeshes(root) {
  const out = [];
  root.traverse((o) => {
    if (o.isMesh && o.morphTargetInfluences && o.morphTargetInfluences.length) out.push(o);
  });
  return out;
}
