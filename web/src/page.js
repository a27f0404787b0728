// The demo page's shared state: its elements, the three panels, the object the tests read
// (window.animemeDemo), messages, and the GLB download links.

import { ApiError, stats } from './api.js';
import { CurvesPlot } from './curves.js';

export const AVATAR_MODEL = 'grid-s1-arkit';
export const FPS = 60;
export const $ = (sel) => document.querySelector(sel);

export const ui = {
  form: $('#controls'),
  text: $('#text'),
  model: $('#model'),
  method: $('#method'),
  compare: $('#compare'),
  apiKey: $('#api-key'),
  speak: $('#speak'),
  replay: $('#replay'),
  error: $('#error'),
  status: $('#status'),
  audio: $('#audio'),
  audioNote: $('#audio-note'),
  drop: $('#drop'),
  avatarFile: $('#avatar-file'),
  dlGlb: $('#dl-glb'),
  dlGlbB: $('#dl-glb-b'),
  dlCsv: $('#dl-csv'),
  blinks: $('#blinks'),
  intensity: $('#intensity'),
  intensityValue: $('#intensity-value'),
  drive: $('#avatar-drive'),
  voiceFile: $('#voice-file'),
  record: $('#record'),
  voiceClear: $('#voice-clear'),
  voiceName: $('#voice-name'),
  transcript: $('#transcript'),
};

function makePanel(id) {
  const fig = document.getElementById(id);
  return {
    fig,
    title: fig.querySelector('.title'),
    sub: fig.querySelector('.sub'),
    gl: fig.querySelector('.gl'),
    plot: new CurvesPlot(fig.querySelector('canvas.curves')),
    view: null,
  };
}

export const panels = { a: makePanel('view-a'), b: makePanel('view-b'), avatar: makePanel('view-avatar') };

/** What the tests (and a curious developer, from the console) can read. */
export const demo = {
  state: 'starting',
  lastError: null,
  models: [],
  panels,
  clock: { t: 0, playing: false, source: 'none' },
  avatar: { name: null, targets: [], expressions: [], extensions: [], matched: [], unmatched: [] },
  voiceLine: null, // the voice line's name while one is set
  avatarDrives: 0, // how many times curves were bound to an avatar (the tests wait on it)
  api: stats,
  influences(key) {
    const p = panels[key];
    return p && p.view ? p.view.influences() : [];
  },
};
window.animemeDemo = demo;

// ---- messages ---------------------------------------------------------------------------------

export function showError(message) {
  demo.lastError = message;
  ui.error.textContent = message;
  ui.error.hidden = false;
}

export function clearError() {
  demo.lastError = null;
  ui.error.hidden = true;
  ui.error.textContent = '';
}

export function say(text) {
  ui.status.textContent = text;
}

export const words = (e) => (e instanceof ApiError ? e.message : `Something went wrong in the page: ${e.message ?? e}`);

// ---- downloads --------------------------------------------------------------------------------

let blobUrls = [];

export function setDownload(a, bytes, filename) {
  const url = URL.createObjectURL(new Blob([bytes], { type: 'model/gltf-binary' }));
  blobUrls.push(url);
  a.href = url;
  a.download = filename;
  a.setAttribute('aria-disabled', 'false');
}

export function resetDownloads() {
  for (const u of blobUrls) URL.revokeObjectURL(u);
  blobUrls = [];
  for (const a of [ui.dlGlb, ui.dlGlbB]) {
    a.removeAttribute('href');
    a.setAttribute('aria-disabled', 'true');
  }
  ui.dlCsv.disabled = true;
}
