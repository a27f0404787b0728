// A three.js view of one face: a GLB with morph targets, posed at a given time.
// FaceView plays the GLB's own `weights` animation (the service's output=glb);
// AvatarView drives a user's avatar by morph-target name from ARKit-named curves.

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
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const SKIN = new Color(0xe0b39a);

function parseGLB(bytes) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(bytes, '', resolve, (e) => reject(new Error(`not a readable glTF binary: ${e.message ?? e}`)));
  });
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
    const gltf = await parseGLB(bytes);
    if (this.root) this.scene.remove(this.root);
    this.root = gltf.scene;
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

/** "mouthSmile_L", "Mouth.Smile.L", "ARKit_mouthSmileLeft" -> one comparable key. */
export function targetKey(name) {
  let s = String(name);
  const dot = s.lastIndexOf('.');
  if (dot >= 0 && dot < s.length - 1 && /^[A-Za-z]/.test(s.slice(dot + 1)) && s.slice(dot + 1).length > 3) s = s.slice(dot + 1);
  s = s.replace(/^(arkit|blendshape\d*|bs|morph)[_\-.:]/i, '');
  s = s.replace(/[_\-.\s]L$/i, 'Left').replace(/[_\-.\s]R$/i, 'Right');
  return s.toLowerCase().replace(/[^a-z0-9]/g, '');
}

export class AvatarView extends FaceView {
  prepareMaterials() {
    // A user's avatar keeps its own materials.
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
    return meshes;
  }

  /** The avatar's morph-target names (union over meshes). */
  targetNames() {
    const names = new Set();
    for (const m of this.meshes || []) for (const k of Object.keys(m.morphTargetDictionary || {})) names.add(k);
    return [...names];
  }

  /**
   * Bind ARKit-named curves to the avatar's targets by name.
   * curves: {times, channels, values}. Returns {matched: [avatar target names driven],
   * channels: [curve channels used], unmatched: [curve channels the avatar lacks]}.
   */
  bind(curves) {
    const byKey = new Map(curves.channels.map((c, j) => [targetKey(c), j]));
    const links = [];
    const matched = new Set();
    const used = new Set();
    for (const mesh of this.meshes || []) {
      for (const [name, i] of Object.entries(mesh.morphTargetDictionary || {})) {
        const j = byKey.get(targetKey(name));
        if (j === undefined) continue;
        links.push({ mesh, i, j });
        matched.add(name);
        used.add(curves.channels[j]);
      }
    }
    this.binding = { curves, links };
    return {
      matched: [...matched],
      channels: [...used],
      unmatched: curves.channels.filter((c) => !used.has(c) && !c.startsWith('_')),
    };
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
    const k1 = Math.min(k + 1, T - 1);
    const span = times[k1] - times[k] || 1;
    const a = Math.min(Math.max((t - times[k]) / span, 0), 1);
    for (const { mesh, i, j } of this.binding.links) {
      const v = values[k][j] * (1 - a) + values[k1][j] * a;
      mesh.morphTargetInfluences[i] = Math.min(Math.max(v, 0), 1);
    }
  }
}
