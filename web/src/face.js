// A three.js view of one face: a GLB with morph targets, posed at a given time.
// FaceView plays the GLB's own `weights` animation (the service's output=glb);
// AvatarView drives a user's avatar by name from the service's curves: its morph targets, or a
// VRM's expressions (VRM 0.x blendShapeMaster, VRM 1.0 VRMC_vrm), with ARKit or Oculus viseme names.
// Avatars load as people export them: meshopt (EXT_meshopt_compression) and Draco
// (KHR_draco_mesh_compression) meshes, KTX2/Basis textures (KHR_texture_basisu), with the decoders
// three.js ships, served by the service from decoders/ (web/copy-decoders.mjs copies them).

import {
  AmbientLight,
  AnimationMixer,
  Box3,
  Color,
  DirectionalLight,
  DoubleSide,
  LoopOnce,
  MeshStandardMaterial,
  NumberKeyframeTrack,
  PerspectiveCamera,
  Scene,
  Vector3,
  WebGLRenderer,
} from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { KTX2Loader } from 'three/addons/loaders/KTX2Loader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { VRMLoaderPlugin, VRMUtils } from '@pixiv/three-vrm';

const SKIN = new Color(0xe0b39a);
// The decoders' folder, next to the page (service/static/decoders/).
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
function parseGLB(bytes, { renderer = null, vrm = false } = {}) {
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

export class FaceView {
  constructor(host) {
    this.host = host;
    this.scene = new Scene();
    this.scene.background = new Color(0x1d2430);
    this.camera = new PerspectiveCamera(30, 1, 0.01, 1e5);
    this.scene.add(new AmbientLight(0xffffff, 0.9));
    const key = new DirectionalLight(0xffffff, 2.2);
    key.position.set(0.6, 0.8, 1.5);
    this.scene.add(key);
    const rim = new DirectionalLight(0x9fc3ff, 0.8);
    rim.position.set(-1.2, 0.3, -0.5);
    this.scene.add(rim);
    this.root = null;
    this.mixer = null;
    this.action = null;
    this.renderer = null;
    try {
      this.renderer = new WebGLRenderer({ antialias: true });
      this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
      host.appendChild(this.renderer.domElement);
      this.controls = new OrbitControls(this.camera, this.renderer.domElement);
      this.controls.enableDamping = false;
    } catch (e) {
      const p = document.createElement('p');
      p.className = 'no-webgl';
      p.textContent = `This browser could not start WebGL (${e.message}); the animation still runs and the curves below show it.`;
      host.appendChild(p);
    }
    this.resize();
    // Panels change width when side-by-side or the avatar comes and goes: keep the aspect right.
    if (typeof ResizeObserver !== 'undefined') {
      new ResizeObserver(() => {
        this.resize();
        this.render();
      }).observe(host);
    }
  }

  resize() {
    const w = this.host.clientWidth || 320;
    const h = this.host.clientHeight || 320;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    if (this.renderer) this.renderer.setSize(w, h, false);
  }

  /** Replace the shown model with the GLB in `bytes`. Returns the morph meshes found. */
  async load(bytes) {
    const gltf = await parseGLB(bytes, this.loaderOptions());
    if (this.root) this.scene.remove(this.root);
    this.gltf = gltf;
    this.root = gltf.scene;
    this.adopt(gltf);
    this.scene.add(this.root);
    this.prepareMaterials();
    this.frame();
    this.meshes = morphMeshes(this.root);
    this.clip = gltf.animations[0] ?? null;
    this.mixer = null;
    this.action = null;
    if (this.clip) {
      this.mixer = new AnimationMixer(this.root);
      this.action = this.mixer.clipAction(this.clip);
      this.action.setLoop(LoopOnce, 1);
      this.action.clampWhenFinished = true;
      this.action.play();
      this.setTime(0);
    }
    this.render();
    return this.meshes;
  }

  /** Options for parseGLB: the service's own GLBs need no VRM or textures. */
  loaderOptions() {
    return {};
  }

  /** A hook for subclasses, called with the parsed glTF before it is shown. */
  adopt(gltf) {} // eslint-disable-line no-unused-vars

  prepareMaterials() {
    this.root.traverse((o) => {
      if (!o.isMesh) return;
      // The service's face meshes come without materials: give them skin, both sides lit.
      const m = o.material;
      if (!m || (m.name === '' && !m.map && m.color && m.color.getHex() === 0xffffff)) {
        o.material = new MeshStandardMaterial({ color: SKIN, roughness: 0.65, metalness: 0.0, side: DoubleSide, flatShading: false });
      }
    });
  }

  /** Put the camera in front of the model (+z is the face's front in glTF) and aim at its middle. */
  frame(objects = [this.root]) {
    const box = new Box3();
    for (const o of objects) box.expandByObject(o);
    if (box.isEmpty()) return;
    const size = box.getSize(new Vector3());
    const centre = box.getCenter(new Vector3());
    const radius = Math.max(size.x, size.y, size.z) * 0.5 || 1;
    const dist = radius / Math.sin((this.camera.fov * Math.PI) / 360) * 1.05;
    this.camera.position.set(centre.x, centre.y, centre.z + dist);
    this.camera.near = dist / 100;
    this.camera.far = dist * 100;
    this.camera.updateProjectionMatrix();
    if (this.controls) {
      this.controls.target.copy(centre);
      this.controls.update();
    }
  }

  /** The weights track of the GLB's animation: {times, values (T*N), n, names}. */
  weightsTrack() {
    if (!this.clip) return null;
    const track = this.clip.tracks.find((t) => t instanceof NumberKeyframeTrack && t.name.endsWith('.morphTargetInfluences'));
    if (!track) return null;
    const n = track.values.length / track.times.length;
    const mesh = this.meshes && this.meshes[0];
    const dict = mesh && mesh.morphTargetDictionary;
    const names = new Array(n).fill(0).map((_, i) => `w${i}`);
    if (dict) for (const [k, i] of Object.entries(dict)) if (i < n) names[i] = k;
    return { times: track.times, values: track.values, n, names };
  }

  get duration() {
    return this.clip ? this.clip.duration : 0;
  }

  setTime(t) {
    // Pose the face at t directly (the audio is the clock): a finished LoopOnce action pauses
    // itself, so wake it, set its time and apply it with a zero step.
    if (!this.action) return;
    this.action.enabled = true;
    this.action.paused = false;
    this.action.time = Math.min(Math.max(t, 0), this.duration);
    this.mixer.update(0);
  }

  render() {
    if (this.renderer) this.renderer.render(this.scene, this.camera);
  }

  /** Current morph-target influences of every morph mesh (for the tests and the page's readout). */
  influences() {
    return (this.meshes || []).map((m) => Array.from(m.morphTargetInfluences));
  }
}

// VRChat spells the Oculus visemes "vrc.v_aa", with ih/oh/ou for I/O/U.
const VRC_VISEMES = { sil: 'sil', pp: 'PP', ff: 'FF', th: 'TH', dd: 'DD', kk: 'kk', ch: 'CH', ss: 'SS', nn: 'nn', rr: 'RR', aa: 'aa', e: 'E', ih: 'I', oh: 'O', ou: 'U' };

/** "mouthSmile_L", "Mouth.Smile.L", "ARKit_mouthSmileLeft", "vrc.v_aa" -> one comparable key. */
export function targetKey(name) {
  let s = String(name);
  const vrc = /^vrc\.v_([a-z]+)$/i.exec(s);
  if (vrc && VRC_VISEMES[vrc[1].toLowerCase()]) s = `viseme_${VRC_VISEMES[vrc[1].toLowerCase()]}`;
  const dot = s.lastIndexOf('.');
  if (dot >= 0 && dot < s.length - 1 && /^[A-Za-z]/.test(s.slice(dot + 1)) && s.slice(dot + 1).length > 3) s = s.slice(dot + 1);
  s = s.replace(/^(arkit|blendshape\d*|bs|morph)[_\-.:]/i, '');
  s = s.replace(/[_\-.\s]L$/i, 'Left').replace(/[_\-.\s]R$/i, 'Right');
  return s.toLowerCase().replace(/[^a-z0-9]/g, '');
}

const isViseme = (name) => targetKey(name).startsWith('viseme');
/** Channels that speech moves (the ARKit mouth set); the rest (blinks, eyes, brows) are not. */
const isMouth = (name) => /^(jaw|mouth|cheek|tongue)/.test(targetKey(name));

/**
 * Which curve channels a drive mode uses: "arkit" the model's own (ARKit) channels, "visemes"
 * the 15 Oculus visemes plus the model's channels that are not the mouth (its blinks), "both" all.
 */
export function channelsFor(mode, channels) {
  if (mode === 'arkit') return channels.filter((c) => !isViseme(c));
  if (mode === 'visemes') return channels.filter((c) => isViseme(c) || !isMouth(c));
  return channels.slice();
}

// VRM's own presets, driven when the avatar has no "perfect sync" (ARKit-named) expression for
// them: the five vowels from the Oculus visemes, the blinks from ARKit's eyeBlink channels.
const VRM_PRESETS = { aa: 'viseme_aa', ih: 'viseme_I', ou: 'viseme_U', ee: 'viseme_E', oh: 'viseme_O', blinkLeft: 'eyeBlinkLeft', blinkRight: 'eyeBlinkRight', blink: 'eyeBlinkLeft' };

/** What an avatar can be driven by: {visemes, arkitMouth, vrmVowels} booleans from its target names. */
export function avatarKinds(names, expressionNames = []) {
  const all = [...names, ...expressionNames];
  return {
    visemes: all.some(isViseme),
    arkitMouth: all.some(isMouth),
    vrmVowels: ['aa', 'ih', 'ou', 'ee', 'oh'].some((n) => expressionNames.includes(n)),
  };
}

/** "auto" made concrete: the visemes for an avatar that has them (or only VRM vowels), else ARKit. */
export function autoMode(kinds) {
  return kinds.visemes || (kinds.vrmVowels && !kinds.arkitMouth) ? 'visemes' : 'arkit';
}

export class AvatarView extends FaceView {
  prepareMaterials() {
    // A user's avatar keeps its own materials.
  }

  loaderOptions() {
    return { renderer: this.renderer, vrm: true };
  }

  adopt(gltf) {
    this.vrm = gltf.userData.vrm ?? null;
    this.expressionManager = (this.vrm && this.vrm.expressionManager) || gltf.userData.vrmExpressionManager || null;
    // VRM 0.x avatars face -z (1.0 and plain glTF face +z, where the camera is): turn them round.
    if (gltf.parser.json.extensions && gltf.parser.json.extensions.VRM) {
      if (this.vrm) VRMUtils.rotateVRM0(this.vrm);
      else gltf.scene.rotation.y = Math.PI;
    }
  }

  async load(bytes) {
    const meshes = await super.load(bytes);
    // A full-body avatar would show a tiny face: frame the meshes that carry morph targets
    // (head, teeth, eyes), which is where the speech shows.
    if (meshes.length) {
      this.root.updateMatrixWorld(true);
      this.frame(meshes);
    }
    // Its own animations (if any) are not ours to play.
    if (this.mixer) this.mixer.stopAllAction();
    this.mixer = null;
    this.action = null;
    this.binding = null;
    this.extensions = extensionsOf(this.gltf);
    return meshes;
  }

  /** The avatar's morph-target names (union over meshes). */
  targetNames() {
    const names = new Set();
    for (const m of this.meshes || []) for (const k of Object.keys(m.morphTargetDictionary || {})) names.add(k);
    return [...names];
  }

  /** A VRM's expression names (presets as VRM 1.0 names them, then custom ones), or []. */
  expressionNames() {
    return this.expressionManager ? this.expressionManager.expressions.map((e) => e.expressionName) : [];
  }

  /** The concrete drive mode for `mode` ("auto", "arkit", "visemes" or "both"). */
  resolveMode(mode) {
    return mode === 'auto' ? autoMode(avatarKinds(this.targetNames(), this.expressionNames())) : mode;
  }

  /**
   * Bind curves to the avatar by name. curves: {times, channels, values}; mode: see channelsFor.
   * A VRM is driven through its expressions (perfect-sync ARKit names, else its vowel and blink
   * presets), any other avatar through its morph targets. Returns {via, mode, matched: [avatar
   * targets or expressions driven], channels: [curve channels used], unmatched: [offered
   * channels the avatar lacks]}.
   */
  bind(curves, mode = 'auto') {
    mode = this.resolveMode(mode);
    const offered = channelsFor(mode, curves.channels.filter((c) => !c.startsWith('_')));
    const column = new Map(curves.channels.map((c, j) => [c, j]));
    const byKey = new Map(offered.map((c) => [targetKey(c), column.get(c)]));
    const links = [];
    const matched = new Set();
    const used = new Set();
    // Start from the avatar's neutral: what an earlier binding drove and this one does not must not
    // keep its last pose.
    for (const mesh of this.meshes || []) mesh.morphTargetInfluences.fill(0);
    if (this.expressionManager) {
      for (const e of this.expressionManager.expressions) e.weight = 0;
      this.expressionManager.update();
    }
    const link = (target, j, extra) => {
      links.push({ j, ...extra });
      matched.add(target);
      used.add(curves.channels[j]);
    };
    if (this.expressionManager) {
      const names = this.expressionNames();
      const direct = names.filter((n) => byKey.has(targetKey(n)));
      for (const n of direct) link(n, byKey.get(targetKey(n)), { expression: n });
      const has = (re) => direct.some((n) => re.test(targetKey(n)));
      for (const [preset, channel] of Object.entries(VRM_PRESETS)) {
        if (!names.includes(preset) || direct.includes(preset) || !byKey.has(targetKey(channel))) continue;
        if (preset.startsWith('blink') ? has(/^eyeblink/) : has(/^(jaw|mouth)/)) continue; // perfect sync wins
        if (preset === 'blink' && names.includes('blinkLeft') && names.includes('blinkRight')) continue; // no double blink
        link(preset, byKey.get(targetKey(channel)), { expression: preset });
      }
    }
    const via = links.length ? 'expressions' : 'morphs';
    if (!links.length) {
      for (const mesh of this.meshes || []) {
        for (const [name, i] of Object.entries(mesh.morphTargetDictionary || {})) {
          const j = byKey.get(targetKey(name));
          if (j !== undefined) link(name, j, { mesh, i });
        }
      }
    }
    this.binding = { curves, links, via };
    return { via, mode, matched: [...matched], channels: [...used], unmatched: offered.filter((c) => !used.has(c)) };
  }

  get duration() {
    if (!this.binding) return 0;
    const t = this.binding.curves.times;
    return t[t.length - 1];
  }

  setTime(t) {
    if (!this.binding) return;
    const { times, values } = this.binding.curves;
    // Linear interpolation between the two frames around t.
    let k = 0;
    const T = times.length;
    if (t <= times[0]) k = 0;
    else if (t >= times[T - 1]) k = T - 2;
    else {
      let lo = 0;
      let hi = T - 1;
      while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        if (times[mid] <= t) lo = mid;
        else hi = mid;
      }
      k = lo;
    }
    k = Math.max(k, 0);
    const k1 = Math.min(k + 1, T - 1);
    const span = times[k1] - times[k] || 1;
    const a = Math.min(Math.max((t - times[k]) / span, 0), 1);
    for (const { mesh, i, j, expression } of this.binding.links) {
      const v = Math.min(Math.max(values[k][j] * (1 - a) + values[k1][j] * a, 0), 1);
      if (expression) this.expressionManager.setValue(expression, v);
      else mesh.morphTargetInfluences[i] = v;
    }
    // The expressions write their binds' morph-target influences.
    if (this.binding.via === 'expressions') this.expressionManager.update();
  }
}
