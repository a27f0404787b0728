// A three.js view of one face: a GLB with morph targets, posed at a given time.
// FaceView plays the GLB's own `weights` animation (the service's output=glb); AvatarView
// (avatar.js) drives a user's avatar by name; loader.js loads both.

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
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { morphMeshes, parseGLB } from './loader.js';

export { extensionsOf, morphMeshes } from './loader.js';

const SKIN = new Color(0xe0b39a);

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
    this.frameBox(box);
  }

  /** Put the camera in front of `box` (world space), `box` filling the view. */
  frameBox(box) {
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
    // A points model's GLB says in words what each basis target moves (mesh.extras.targetLabels).
    const meshDef = this.gltf && this.gltf.parser.json.meshes && this.gltf.parser.json.meshes[0];
    const labels = meshDef && meshDef.extras && meshDef.extras.targetLabels;
    if (Array.isArray(labels)) labels.forEach((l, i) => { if (i < n) names[i] = l; });
    return { times: track.times, values: track.values, n, names };
  }

  /** How many morph targets the face has (every primitive of its mesh shares them). */
  targetCount() {
    return this.meshes && this.meshes.length ? this.meshes[0].morphTargetInfluences.length : 0;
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
