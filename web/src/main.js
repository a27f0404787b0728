// The demo page: wires the form to the API, the views and the audio clock.
// Built by `npm run build:web` into service/static/app.js (committed; the service needs no node).

import { ApiError, curvesOf, fetchSpeech, glbBytesOf, glbExtras, phonemesOf, setApiKey, synthesize } from './api.js';
import { AvatarView } from './avatar.js';
import { setupDrop } from './drop.js';
import { FaceView } from './face.js';
import { fillMethods, isWeightsModel, loadModels, models } from './models.js';
import { play, startClock, stop } from './playback.js';
import { setupStreaming } from './stream.js';
import { isAudioFile, setVoiceLine, setupVoice, voiceLine } from './voice.js';
import { AVATAR_MODEL, FPS, clearError, demo, panels, resetDownloads, say, setDownload, showError, ui, words } from './page.js';

let last = null; // the last spoken request and its answers
let avatarBytes = null;
const avatarCache = new Map(); // request JSON -> {curves, segments}, oldest first
const AVATAR_CACHE = 8;

// ---- speaking ---------------------------------------------------------------------------------

// `?wait_s=0` in the page's address sends every request through the job queue (202 + polling).
const WAIT_S = new URLSearchParams(window.location.search).get('wait_s');

function baseRequest() {
  const req = { model: ui.model.value || 'default', fps: FPS };
  if (WAIT_S !== null && WAIT_S !== '' && Number.isFinite(Number(WAIT_S))) req.wait_s = Number(WAIT_S);
  return req;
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
  const n = panel.view.targetCount();
  panel.sub.textContent = `${n} morph targets · ${track ? track.times.length : '?'} frames · ${panel.view.duration.toFixed(2)} s`;
}

/** The phones a GLB carries (asset.extras), as a `phonemes` request field. */
const timedPhones = (extras) => (extras.phonemes || []).map((p) => ({ phoneme: p.phoneme, start: p.start, end: p.end }));

/**
 * A voice line: aligned once (its first GLB); the other faces and the avatar are asked for by
 * the phones that GLB carries, and the line plays as its own audio.
 */
async function speakLine(line, req, methods, progress) {
  const opts = { what: `Synthesis (${line.label})`, onProgress: progress, audio: line };
  const first = glbBytesOf(await synthesize({ ...req, method: methods[0], output: 'glb', ...(line.transcript ? { transcript: line.transcript } : {}) }, opts));
  const extras = glbExtras(first);
  const source = { phonemes: timedPhones(extras) };
  const rest = methods.slice(1).map((m) => synthesize({ ...req, ...source, method: m, output: 'glb' }, { what: `Synthesis (GLB, ${m})` }));
  const [avatar, ...glbs] = await Promise.all([avatarBytes ? avatarCurves(source) : null, ...rest]);
  const a = extras.audio_input || {};
  const how = a.path === 'aligned' ? `aligned with the transcript${a.confidence != null ? ` (confidence ${Number(a.confidence).toFixed(2)})` : ''}` : 'its phones recognised (no transcript)';
  return { source, avatar, extras, glbs: [first, ...glbs.map(glbBytesOf)], audioUrl: line.url, note: `Speech: your voice line “${line.label}”, ${how}.` };
}

/** A typed sentence: the faces' GLBs and the speech (GET /v1/speech) side by side. */
async function speakText(text, req, methods, progress) {
  const source = { text };
  const glbPs = methods.map((m, i) => synthesize({ ...req, ...source, method: m, output: 'glb' }, { what: `Synthesis (GLB, ${m})`, onProgress: i ? undefined : progress }));
  // No speech (a server without eSpeak NG) leaves the face on a timer, with the reason.
  const speechP = fetchSpeech(text).catch((e) => ({ error: e }));
  const [speech, avatar, ...glbs] = await Promise.all([speechP, avatarBytes ? avatarCurves(source) : null, ...glbPs]);
  const g = glbs.map(glbBytesOf);
  const extras = glbExtras(g[0]);
  const note = speech.url
    ? `Speech: timings and audio from ${speech.path || extras.text_path || 'the service'} (${Math.round(speech.bytes / 1024)} kB).`
    : `The service returned no speech audio for this sentence (${speech.error ? speech.error.message : 'none'}); timings from ${extras.text_path || 'the service'}, the face moves in silence on a timer.`;
  return { source, avatar, extras, glbs: g, audioUrl: speech.url || null, note };
}

async function speak() {
  clearError();
  const line = voiceLine();
  const text = ui.text.value.trim();
  if (!line && !text) {
    showError('Type a sentence first (or give a voice line).');
    return;
  }
  const base = baseRequest();
  const compare = ui.compare.checked;
  const methods = compare ? ['cstv', 'flat'] : [ui.method.value || 'cstv'];
  ui.speak.disabled = true;
  ui.replay.disabled = true;
  demo.state = 'loading';
  stop();
  resetDownloads();
  say(`Synthesising ${line ? `your voice line “${line.label}”` : `“${text}”`} with ${base.model} (${methods.join(' and ')})…`);
  try {
    const progress = (job) => say(`Job ${job.status}${job.stage ? ` (${job.stage})` : ''}${job.progress != null ? ` ${Math.round(job.progress * 100)}%` : ''}…`);
    const req = { ...base, ...avatarFields(base.model) };
    const got = line ? await speakLine(line, req, methods, progress) : await speakText(text, req, methods, progress);
    const segments = timedPhones(got.extras);
    last = { req, source: got.source, methods, audioUrl: got.audioUrl, glbs: got.glbs };
    await loadFace(panels.a, got.glbs[0], `${base.model} · ${methods[0]}`, segments);
    setDownload(ui.dlGlb, got.glbs[0], `animeme-${methods[0]}.glb`);
    if (compare) {
      await loadFace(panels.b, got.glbs[1], `${base.model} · ${methods[1]}`, segments);
      setDownload(ui.dlGlbB, got.glbs[1], `animeme-${methods[1]}.glb`);
      ui.dlGlbB.hidden = false;
    } else {
      panels.b.fig.hidden = true;
      ui.dlGlbB.hidden = true;
    }
    ui.dlCsv.disabled = false;
    if (got.avatar) await driveAvatar(got.avatar);
    ui.audioNote.textContent = got.note;
    say(`Speaking ${line ? `“${line.label}”` : `“${text}”`}: ${panels.a.view.duration.toFixed(2)} s, ${segments.length} phones.`);
    ui.replay.disabled = false;
    await play(last.audioUrl);
  } catch (e) {
    demo.state = 'error';
    showError(words(e));
    say('Nothing to play.');
  } finally {
    ui.speak.disabled = false;
  }
}

// ---- the user's avatar ------------------------------------------------------------------------

/** The avatar's curves for `source` ({text} or {phonemes}), from the model avatars speak with. */
async function avatarCurves(source) {
  if (models.length && !models.some((m) => m.name === AVATAR_MODEL)) {
    throw new ApiError(`Your avatar needs the ${AVATAR_MODEL} model, and this service does not have it (it has: ${[...new Set(models.map((m) => m.name))].join(', ')}).`);
  }
  const method = ui.compare.checked ? 'cstv' : ui.method.value || 'cstv';
  const mode = panels.avatar.view.resolveMode(ui.drive.value);
  // The visemes come after the model's own channels with channels: "both"; the model's
  // non-mouth channels (the blinks) are driven with them.
  const channels = mode === 'arkit' ? {} : { channels: 'both' };
  const req = { ...baseRequest(), ...source, model: AVATAR_MODEL, method, output: 'curves', ...avatarFields(AVATAR_MODEL), ...channels };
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
    stop();
    await driveAvatar(await avatarCurves(last.source));
    await play(last.audioUrl);
  } catch (e) {
    demo.state = 'error';
    showError(words(e));
  }
}

async function loadAvatar(file) {
  clearError();
  const p = panels.avatar;
  if (!/\.(glb|vrm)$/i.test(file.name) && file.type !== 'model/gltf-binary') {
    showError(`“${file.name}” is not a .glb or .vrm file, nor audio: drop a binary glTF avatar whose morph targets (or VRM expressions) have ARKit or Oculus viseme names, or a voice line (WAV, MP3, OGG, FLAC, M4A, WebM).`);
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
    const line = voiceLine();
    if (!text && !line) {
      say(`Loaded ${file.name}. Type a sentence and press Speak.`);
      return;
    }
    say(`Loaded ${file.name} (${targets.length} morph targets); synthesising its curves…`);
    // what was last spoken, if it is still what the page would speak: the avatar joins it
    if (last && (line ? last.audioUrl === line.url : last.source.text === text)) {
      await driveAvatar(await avatarCurves(last.source));
      say(`Your avatar speaks ${line ? `“${line.label}”` : `“${text}”`} with ${AVATAR_MODEL}: ${demo.avatar.matched.length} targets matched by name.`);
      await play(last.audioUrl);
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
    const ans = await synthesize({ ...last.req, ...last.source, method: last.methods[0], output: 'csv' }, { what: 'CSV export' });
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
ui.replay.addEventListener('click', () => play(last && last.audioUrl));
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
// A dropped audio file is a voice line; anything else is taken for an avatar.
setupDrop(ui.avatarFile, (file) => (isAudioFile(file) ? setVoiceLine(file) : loadAvatar(file)));
setupVoice({ file: ui.voiceFile, record: ui.record, clear: ui.voiceClear, name: ui.voiceName, transcript: ui.transcript, text: ui.text }, {
  changed: (line) => { demo.voiceLine = line ? line.label : null; },
  showError,
});
panels.a.plot.draw();
panels.a.view = new FaceView(panels.a.gl);
startClock();
setupStreaming({ form: ui.form, status: say, showError });
loadModels().then(() => { demo.state = 'ready'; });
