// AvatarView drives a user's avatar by name from the service's curves: its morph targets, or a
// VRM's expressions (VRM 0.x blendShapeMaster, VRM 1.0 VRMC_vrm), with ARKit or Oculus viseme names.

import { Box3, Vector3 } from 'three';
import { VRMUtils } from '@pixiv/three-vrm';
import { FaceView } from './face.js';
import { idleBlink, idleSway } from './idle.js';
import { extensionsOf } from './loader.js';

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

// A head bone as rigs name it: "Head", "mixamorig:Head", "J_Bip_C_Head", "head" (not "HeadTop_End").
const HEAD_BONE = /(^|[^a-z])head$/i;

/** World-space box of the vertices that `mesh`'s morph targets move (the face), or an empty box. */
function movedBox(mesh) {
  const box = new Box3();
  const targets = mesh.geometry.morphAttributes.position || [];
  const n = mesh.geometry.attributes.position.count;
  const moved = new Uint8Array(n);
  for (const t of targets) {
    for (let i = 0; i < n; i++) {
      if (!moved[i] && Math.abs(t.getX(i)) + Math.abs(t.getY(i)) + Math.abs(t.getZ(i)) > 1e-5) moved[i] = 1;
    }
  }
  const saved = Array.from(mesh.morphTargetInfluences);
  mesh.morphTargetInfluences.fill(0); // the rest pose, skinned as it is shown
  const v = new Vector3();
  for (let i = 0; i < n; i++) if (moved[i]) box.expandByPoint(mesh.getVertexPosition(i, v).applyMatrix4(mesh.matrixWorld));
  saved.forEach((x, i) => { mesh.morphTargetInfluences[i] = x; });
  return box;
}

/**
 * The box to frame on an avatar: the head. What its morph targets move (the face; on a
 * full-body avatar, the same whether the head is a mesh of its own or part of one body mesh),
 * grown to the whole head with a margin (what moves is about half the head's height). Without morphs that
 * move anything, a head bone's neighbourhood; failing that the morph meshes.
 */
export function headBox(root, meshes) {
  const face = new Box3();
  for (const m of meshes) face.union(movedBox(m));
  const all = new Box3().setFromObject(root);
  const morphs = new Box3();
  for (const m of meshes) morphs.expandByObject(m);
  if (!face.isEmpty()) {
    const size = face.getSize(new Vector3());
    // never more than the morph meshes (a head of its own whose targets move most of it)
    const h = Math.min(Math.max(size.y / 0.45, size.x * 1.4), 1.1 * morphs.getSize(new Vector3()).y);
    const c = face.getCenter(new Vector3());
    c.y += 0.05 * h; // the face sits in the head's lower part
    return new Box3().setFromCenterAndSize(c, new Vector3(h * 0.85, h, Math.max(size.z, h * 0.8)));
  }
  let head = null;
  root.traverse((o) => { if (!head && o.isBone && HEAD_BONE.test(o.name)) head = o; });
  if (head && !all.isEmpty()) {
    const h = 0.14 * all.getSize(new Vector3()).y;
    const c = head.getWorldPosition(new Vector3());
    c.y += 0.4 * h;
    return new Box3().setFromCenterAndSize(c, new Vector3(h, h, h));
  }
  return morphs;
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
    this.baseRotation = undefined; // the sway turns about the new avatar's own orientation
    const meshes = await super.load(bytes);
    // A full-body avatar would show a tiny face (or a T-pose): frame the head.
    if (meshes.length) {
      this.root.updateMatrixWorld(true);
      this.frameBox(headBox(this.root, meshes));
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

  /** Seconds the face has been idle (after a line), for its idle blinks; 0 while it speaks. */
  setIdle(s) {
    this.idleS = s;
  }

  setTime(t) {
    if (!this.binding) return;
    const { times, values, channels } = this.binding.curves;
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
    const lid = this.idleS > 0 && t >= times[T - 1] ? idleBlink(this.idleS) : 0;
    for (const { mesh, i, j, expression } of this.binding.links) {
      let v = Math.min(Math.max(values[k][j] * (1 - a) + values[k1][j] * a, 0), 1);
      if (lid > 0 && /^eyeBlink(Left|Right)$/.test(channels[j])) v = Math.max(v, lid);
      if (expression) this.expressionManager.setValue(expression, v);
      else mesh.morphTargetInfluences[i] = v;
    }
    // The expressions write their binds' morph-target influences.
    if (this.binding.via === 'expressions') this.expressionManager.update();
    this.sway(t + (this.idleS || 0));
  }

  /** The slight idle sway of the whole avatar about its loaded orientation. */
  sway(t) {
    if (!this.root) return;
    if (this.baseRotation === undefined) this.baseRotation = { y: this.root.rotation.y, x: this.root.rotation.x };
    const { yaw, pitch } = idleSway(t);
    this.root.rotation.y = this.baseRotation.y + yaw;
    this.root.rotation.x = this.baseRotation.x + pitch;
  }
}
