// The demo page: wires the form to the API, the views and the audio clock.
// Built by `npm run build:web` into service/static/app.js (committed; the service needs no node).

import { ApiError, audioOf, curvesOf, glbBytesOf, listModels, phonemesOf, setApiKey, synthesize } from './api.js';
import { AvatarView } from './avatar.js';
import { setupDrop } from './drop.js';
import { FaceView } from './face.js';
import { setupStreaming } from './stream.js';
import { AVATAR_MODEL, FPS, clearError, demo, panels, resetDownloads, say, setDownload, showError, ui, words } from './page.js';

let models = [];
let last = null; // the last spoken request and its answers
let avatarBytes = null;
const avatarCache = new Map(); // request JSON -> {curves, segments}, oldest first
const AVATAR_CACHE = 8;

// ---- models -----------------------------------------------------------------------------------

function methodsFor(modelName) {
  const m = models.find((x) => x.name === modelName) ?? models.find((x) => x.isDefault);
  // The API's methods (service/schemas.py `Method`) unless the model lists its own.
  return (m && m.methods) || ['cstv', 'citv', 'flat', 'dominance'];
}

function fillMethods() {
  const keep = ui.method.value;
  const methods = methodsFor(ui.model.value);
  ui.method.replaceChildren(...methods.map((m) => new Option(m, m)));
  ui.method.value = methods.includes(keep) ? keep : methods.includes('cstv') ? 'cstv' : methods[0];
}

async function loadModels() {
  try {
    models = await listModels();
    demo.models = models;
  } catch (e) {
    showError(`${words(e)}\nThe page will still try the service's default model.`);
    say('Could not list the models.');
    return;
  }
  const names = [...new Set(models.map((m) => m.name))];
  const opts = names.map((n) => {
    const vs = models.filter((m) => m.name === n);
    const latest = vs[vs.length - 1];
    const version = latest.version == null ? null : /^\d+$/.test(String(latest.version)) ? `v${latest.version}` : String(latest.version);
    const bits = [latest.kind, version, vs.some((m) => m.isDefault) ? 'default' : null].filter(Boolean);
    return new Option(bits.length ? `${n} (${bits.join(', ')})` : n, n);
  });
  if (!names.length) {
    say('The service lists no models yet.');
    return;
  }
  ui.model.replaceChildren(...opts);
  const def = models.find((m) => m.isDefault);
  ui.model.value = def ? def.name : names[0];
  fillMethods();
  say(`${names.length} model${names.length === 1 ? '' : 's'} available. Type a sentence and press Speak.`);
}

// ---- playback ---------------------------------------------------------------------------------

const clock = {
  t0: 0,
  duration: 0,
  audio: null,
  playing: false,
  idleFrom: null, // performance.now() when the face last stopped speaking
  now() {
    if (!this.playing) return demo.clock.t;
    const a = this.audio;
    let t;
    if (a && !a.paused && !a.ended && a.currentTime > 0) t = a.currentTime;
    else t = (performance.now() - this.t0) / 1000;
    if (a && a.ended) t = Math.max(t, this.duration);
    return t;
  },
};

function activeViews() {
  return Object.values(panels).filter((p) => p.view && !p.fig.hidden);
}

async function play() {
  const views = activeViews();
  clock.duration = Math.max(0, ...views.map((p) => p.view.duration));
  clock.audio = null;
  demo.clock.source = 'timer';
  if (last && last.audioUrl) {
    ui.audio.src = last.audioUrl;
    ui.audio.currentTime = 0;
    try {
      await ui.audio.play();
      clock.audio = ui.audio;
      demo.clock.source = 'audio';
    } catch (e) {
      ui.audioNote.textContent = `The browser would not play the speech (${e.message}); the face moves on a timer instead.`;
    }
  }
  clock.t0 = performance.now();
  clock.playing = true;
  demo.clock.playing = true;
  demo.state = 'playing';
}

function tick() {
  const t = clock.now();
  if (clock.playing && t >= clock.duration + 0.05 && (!clock.audio || clock.audio.ended || clock.audio.paused)) {
    clock.playing = false;
    demo.clock.playing = false;
    demo.state = 'done';
  }
  demo.clock.t = Math.min(t, clock.duration || t);
  // After a line the avatar idles (blinks, a slight sway) instead of freezing on its last frame.
  if (clock.playing) clock.idleFrom = null;
  else if (clock.idleFrom == null) clock.idleFrom = performance.now();
  const idle = clock.idleFrom == null ? 0 : (performance.now() - clock.idleFrom) / 1000;
  for (const p of Object.values(panels)) {
    if (!p.view || p.fig.hidden) continue;
    if (p.view.setIdle) p.view.setIdle(idle);
    p.view.setTime(demo.clock.t);
    p.view.render();
    if (p.plot.data) p.plot.setTime(demo.clock.t);
  }
  requestAnimationFrame(tick);
}

// ---- speaking ---------------------------------------------------------------------------------

// `?wait_s=0` in the page's address sends every request through the job queue (202 + polling).
const WAIT_S = new URLSearchParams(window.location.search).get('wait_s');

function baseRequest() {
  const req = { text: ui.text.value.trim(), model: ui.model.value || 'default', fps: FPS };
  if (WAIT_S !== null && WAIT_S !== '' && Number.isFinite(Number(WAIT_S))) req.wait_s = Number(WAIT_S);
  return req;
}

function isWeightsModel(name) {
  const m = models.find((x) => x.name === name) ?? (name === 'default' ? models.find((x) => x.isDefault) : null);
  return Boolean(m && m.kind === 'weights');
}

/**
 * The avatar options for a request to `model` (docs/formats.md, "Avatar options"): `intensity`
 * scales any model's displacement from its neutral; `blinks` is a weights model's blink layer
 * (a points model has none, so it is left out). The service's defaults (blinks on where the
 * model has them, intensity 1) are not sent.
 */
function avatarFields(model) {
  const out = {};
  if (isWeightsModel(model) && !ui.blinks.checked) out.blinks = false;
  const k = Number(ui.intensity.value);
  if (Number.isFinite(k) && Math.abs(k - 1) > 1e-9) out.intensity = k;
  return out;
}

async function loadFace(panel, bytes, label, segments) {
  if (!panel.view) panel.view = new FaceView(panel.gl);
  panel.fig.hidden = false;
  panel.view.resize();
  const meshes = await panel.view.load(bytes);
  for (const hint of panel.gl.querySelectorAll('.hint')) hint.remove();
  if (!meshes.length) throw new ApiError(`The ${label} GLB has no mesh with morph targets`);
  if (!panel.view.clip) throw new ApiError(`The ${label} GLB has no animation`);
  const track = panel.view.weightsTrack();
  if (track) panel.plot.set(track, segments);
  panel.title.textContent = label;
  const n = meshes[0].morphTargetInfluences.length;
  panel.sub.textContent = `${n} morph targets · ${track ? track.times.length : '?'} frames · ${panel.view.duration.toFixed(2)} s`;
}

async function speak() {
  clearError();
  const req = baseRequest();
  if (!req.text) {
    showError('Type a sentence first.');
    return;
  }
  const compare = ui.compare.checked;
  const methods = compare ? ['cstv', 'flat'] : [ui.method.value || 'cstv'];
  ui.speak.disabled = true;
  ui.replay.disabled = true;
  demo.state = 'loading';
  clock.playing = false;
  ui.audio.pause();
  resetDownloads();
  say(`Synthesising “${req.text}” with ${req.model} (${methods.join(' and ')})…`);
  try {
    const progress = (job) => say(`Job ${job.status}${job.stage ? ` (${job.stage})` : ''}${job.progress != null ? ` ${Math.round(job.progress * 100)}%` : ''}…`);
    const fields = avatarFields(req.model);
    const curvesP = synthesize({ ...req, ...fields, method: methods[0], output: 'curves' }, { what: 'Synthesis (curves)', onProgress: progress });
    const glbPs = methods.map((m) => synthesize({ ...req, ...fields, method: m, output: 'glb' }, { what: `Synthesis (GLB, ${m})` }));
    const avatarP = avatarBytes ? avatarCurves(req.text) : Promise.resolve(null);
    // Wait for all of them together, so that a failure of one is never left unhandled.
    const [curves, avatarAnswer, ...glbs] = await Promise.all([curvesP, avatarP, ...glbPs]);
    const json = curves.kind === 'json' ? curves.json : {};
    const audio = audioOf(json, curves.headers);
    const segments = phonemesOf(json);
    last = { req: { ...req, ...fields }, methods, json, audioUrl: audio ? audio.url : null, glbs: glbs.map(glbBytesOf) };
    await loadFace(panels.a, last.glbs[0], `${req.model} · ${methods[0]}`, segments);
    setDownload(ui.dlGlb, last.glbs[0], `animeme-${methods[0]}.glb`);
    if (compare) {
      await loadFace(panels.b, last.glbs[1], `${req.model} · ${methods[1]}`, segments);
      setDownload(ui.dlGlbB, last.glbs[1], `animeme-${methods[1]}.glb`);
      ui.dlGlbB.hidden = false;
    } else {
      panels.b.fig.hidden = true;
      ui.dlGlbB.hidden = true;
    }
    ui.dlCsv.disabled = false;
    if (avatarAnswer) await driveAvatar(avatarAnswer);
    // The response's `text` block says which path timed the phones (worker/formats/text.py).
    const textInfo = json.text && typeof json.text === 'object' ? json.text : {};
    const path = textInfo.path ?? json.text_path ?? (json.tts && json.tts.engine) ?? null;
    ui.audioNote.textContent = audio
      ? `Speech: ${path ? `timings and audio from ${typeof path === 'string' ? path : JSON.stringify(path)}` : 'the service\'s synthesised WAV'}.`
      : `The service returned no speech audio for this request${path ? ` (timings from ${path})` : ''}, so the face moves in silence on a timer.`;
    say(`Speaking “${req.text}”: ${panels.a.view.duration.toFixed(2)} s${segments ? `, ${segments.length} phones` : ''}.`);
    ui.replay.disabled = false;
    await play();
  } catch (e) {
    demo.state = 'error';
    showError(words(e));
    say('Nothing to play.');
  } finally {
    ui.speak.disabled = false;
  }
}

// ---- the user's avatar ------------------------------------------------------------------------

async function avatarCurves(text) {
  if (models.length && !models.some((m) => m.name === AVATAR_MODEL)) {
    throw new ApiError(`Your avatar needs the ${AVATAR_MODEL} model, and this service does not have it (it has: ${[...new Set(models.map((m) => m.name))].join(', ')}).`);
  }
  const method = ui.compare.checked ? 'cstv' : ui.method.value || 'cstv';
  const mode = panels.avatar.view.resolveMode(ui.drive.value);
  // The visemes come after the model's own channels with channels: "both"; the model's
  // non-mouth channels (the blinks) are driven with them.
  const channels = mode === 'arkit' ? {} : { channels: 'both' };
  const req = { ...baseRequest(), text, model: AVATAR_MODEL, method, output: 'curves', ...avatarFields(AVATAR_MODEL), ...channels };
  // The same request gives the same curves (blinks are seeded): another avatar dropped on the same
  // sentence, or a control set back, reuses them instead of asking again.
  const key = JSON.stringify(req);
  let answer = avatarCache.get(key);
  if (!answer) {
    const ans = await synthesize(req, { what: `Synthesis for your avatar (${AVATAR_MODEL})` });
    if (ans.kind !== 'json') throw new ApiError('The service answered a curves request with no JSON');
    answer = { curves: curvesOf(ans.json), segments: phonemesOf(ans.json) };
    avatarCache.set(key, answer);
    while (avatarCache.size > AVATAR_CACHE) avatarCache.delete(avatarCache.keys().next().value);
  }
  return { ...answer, mode, req };
}

const MODE_WORDS = { arkit: 'ARKit names', visemes: 'Oculus visemes (and blinks)', both: 'ARKit names and Oculus visemes' };

async function driveAvatar({ curves, segments, mode }) {
  const p = panels.avatar;
  const res = p.view.bind(curves, mode);
  Object.assign(demo.avatar, { matched: res.matched, unmatched: res.unmatched, channels: res.channels, via: res.via, mode: res.mode });
  demo.avatarDrives += 1;
  const C = curves.channels.filter((c) => !c.startsWith('_')).length;
  const idx = curves.channels.map((c, j) => j).filter((j) => res.channels.includes(curves.channels[j]));
  p.plot.set({ times: curves.times, values: curves.values.map((row) => idx.map((j) => row[j])), n: idx.length, names: idx.map((j) => curves.channels[j]) }, segments);
  const what = res.via === 'expressions' ? 'VRM expressions' : 'morph targets';
  p.sub.textContent = `${MODE_WORDS[res.mode]}: ${res.channels.length} of ${C} ${AVATAR_MODEL} channels drive ${res.matched.length} ${what} by name`;
  if (!res.matched.length) {
    const has = res.mode === 'arkit' ? 'an ARKit name' : 'an Oculus viseme name (viseme_aa, viseme_PP…) or ARKit blink name';
    showError(`None of your avatar's ${what} has ${has} that the ${AVATAR_MODEL} model drives (it drives: ${res.unmatched.join(', ')}).`);
  }
}

/** Ask again for the avatar's curves (the blinks, intensity or drive mode changed) and play. */
async function redriveAvatar() {
  if (!avatarBytes || !last || demo.state === 'loading') return;
  clearError();
  try {
    demo.state = 'loading';
    clock.playing = false;
    await driveAvatar(await avatarCurves(last.req.text));
    await play();
  } catch (e) {
    demo.state = 'error';
    showError(words(e));
  }
}

async function loadAvatar(file) {
  clearError();
  const p = panels.avatar;
  if (!/\.(glb|vrm)$/i.test(file.name) && file.type !== 'model/gltf-binary') {
    showError(`“${file.name}” is not a .glb or .vrm file: drop a binary glTF avatar whose morph targets (or VRM expressions) have ARKit or Oculus viseme names.`);
    return;
  }
  try {
    const bytes = await file.arrayBuffer();
    if (!p.view) {
      p.fig.hidden = false;
      p.view = new AvatarView(p.gl);
    }
    p.fig.hidden = false;
    p.view.resize();
    const meshes = await p.view.load(bytes);
    const targets = p.view.targetNames();
    const expressions = p.view.expressionNames();
    const extensions = p.view.extensions;
    demo.avatar = { name: file.name, targets, expressions, extensions, matched: [], unmatched: [] };
    p.title.textContent = `your avatar · ${file.name}`;
    if (!meshes.length) {
      showError(`“${file.name}” has no morph targets, so there is nothing to drive. An ARKit-rigged avatar has targets named jawOpen, mouthClose, mouthFunnel…`);
      p.sub.textContent = 'no morph targets';
      return;
    }
    p.sub.textContent = [`${targets.length} morph targets`, expressions.length ? `${expressions.length} VRM expressions` : null, ...extensions].filter(Boolean).join(' · ');
    avatarBytes = bytes;
    demo.state = 'avatar-loaded';
    const text = ui.text.value.trim();
    if (!text) {
      say(`Loaded ${file.name}. Type a sentence and press Speak.`);
      return;
    }
    say(`Loaded ${file.name} (${targets.length} morph targets); synthesising its curves…`);
    if (last && last.req.text === text) {
      await driveAvatar(await avatarCurves(text));
      say(`Your avatar speaks “${text}” with ${AVATAR_MODEL}: ${demo.avatar.matched.length} targets matched by name.`);
      await play();
    } else {
      await speak();
    }
  } catch (e) {
    demo.state = 'error';
    if (!avatarBytes) p.fig.hidden = true; // nothing loaded yet: no empty panel
    showError(e instanceof ApiError ? e.message : `Could not load “${file.name}”: ${e.message ?? e}`);
  }
}

// ---- downloads --------------------------------------------------------------------------------

async function downloadCsv() {
  if (!last) return;
  clearError();
  try {
    const ans = await synthesize({ ...last.req, method: last.methods[0], output: 'csv' }, { what: 'CSV export' });
    const body = ans.kind === 'binary' ? ans.bytes : JSON.stringify(ans.json);
    const url = URL.createObjectURL(new Blob([body], { type: 'text/csv' }));
    const a = document.createElement('a');
    a.href = url;
    a.download = `animeme-${last.methods[0]}.csv`;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  } catch (e) {
    showError(words(e));
  }
}

// ---- start ------------------------------------------------------------------------------------

ui.form.addEventListener('submit', (e) => {
  e.preventDefault();
  speak();
});
ui.replay.addEventListener('click', () => play());
ui.model.addEventListener('change', fillMethods);
// The key lives for this tab only (sessionStorage), never in the page's address.
ui.apiKey.value = sessionStorage.getItem('animeme-api-key') || '';
setApiKey(ui.apiKey.value);
ui.apiKey.addEventListener('change', () => {
  setApiKey(ui.apiKey.value);
  sessionStorage.setItem('animeme-api-key', ui.apiKey.value.trim());
  clearError();
  loadModels();
});
ui.compare.addEventListener('change', () => {
  ui.method.disabled = ui.compare.checked;
  if (!ui.compare.checked) {
    panels.b.fig.hidden = true;
    ui.dlGlbB.hidden = true;
  }
});
ui.dlCsv.addEventListener('click', downloadCsv);
const showIntensity = () => {
  ui.intensityValue.textContent = `${Number(ui.intensity.value).toFixed(2)}×`;
};
ui.intensity.addEventListener('input', showIntensity);
showIntensity();
// A finished slide (or a toggle) re-asks for the avatar's curves; the faces get it on the next Speak.
for (const el of [ui.intensity, ui.blinks, ui.drive]) el.addEventListener('change', redriveAvatar);
window.addEventListener('resize', () => {
  for (const p of Object.values(panels)) if (p.view) p.view.resize();
});
setupDrop(ui.avatarFile, loadAvatar);
panels.a.plot.draw();
panels.a.view = new FaceView(panels.a.gl);
requestAnimationFrame(tick);
setupStreaming({ form: ui.form, status: say, showError });
loadModels().then(() => { demo.state = 'ready'; });
