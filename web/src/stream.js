// The demo's streaming mode: WS /v1/stream (docs/service.md, "Streaming").
// "Stream" sends the sentence word by word, as a chatbot's TTS would (each word a `text`
// message, timed by eSpeak NG after the last), and drives a face with the frames as they
// arrive: the face moves while words are still being sent, before the sentence ends.
// A browser's WebSocket cannot set headers: with an API key set, it goes in `start`'s `api_key`.
// main.js only calls setupStreaming(); everything else of the mode lives here.

import { getApiKey, glbBytesOf, synthesize } from './api.js';
import { CurvesPlot } from './curves.js';
import { FaceView } from './face.js';

const MODEL = 'grid-s1-arkit';
const FPS = 60;
const LOOKAHEAD_MS = 150;
const WORD_GAP_MS = 260; // how fast the "TTS" hands over words
// A voice agent's rule: a frame leaves once one phone follows its own, by the look-ahead, not
// once every phone its context reads has arrived (docs/service.md, "Low latency, against the
// captured face": it scores almost as the offline result against capture)
const SENDING_RULE = { context_phones: 1, final_ahead: 0 };

/** A neutral GLB of the model (a short silence), whose morph targets the frames drive. */
async function neutralFace() {
  const answer = await synthesize({ model: MODEL, fps: FPS, output: 'glb', blinks: false,
    phonemes: [{ phoneme: 'SIL', start: 0, end: 0.1 }] }, { what: 'The streaming face' });
  return glbBytesOf(answer);
}

function streamUrl() {
  const u = new URL('/v1/stream', window.location.href);
  u.protocol = u.protocol === 'https:' ? 'wss:' : 'ws:';
  return u.href;
}

class StreamPanel {
  constructor(stage) {
    this.fig = document.createElement('figure');
    this.fig.className = 'view';
    this.fig.id = 'view-stream';
    this.fig.innerHTML = '<figcaption><span class="title">streaming · WS /v1/stream</span> <span class="sub"></span></figcaption><div class="gl"></div><p class="stream-log"></p><canvas class="curves"></canvas>';
    stage.prepend(this.fig);
    this.sub = this.fig.querySelector('.sub');
    this.log = this.fig.querySelector('.stream-log');
    this.view = new FaceView(this.fig.querySelector('.gl'));
    this.plot = new CurvesPlot(this.fig.querySelector('canvas.curves'));
    this.frames = [];
    this.channels = null;
    this.t0 = null;
    this.map = null;
  }

  async ready() {
    if (this.meshes) return;
    const meshes = await this.view.load(await neutralFace());
    if (this.view.mixer) this.view.mixer.stopAllAction();
    this.view.action = null;
    this.meshes = meshes;
    this.view.resize();
  }

  bind(channels) {
    // frame column j -> (mesh, morph target i) by name
    this.channels = channels;
    this.map = [];
    for (const mesh of this.meshes) {
      const dict = mesh.morphTargetDictionary || {};
      channels.forEach((c, j) => { if (dict[c] !== undefined) this.map.push({ mesh, i: dict[c], j }); });
    }
  }

  pose(t) {
    const k = Math.min(Math.floor(t * FPS), this.frames.length - 1);
    if (k < 0 || !this.map) return;
    const f = this.frames[k];
    for (const { mesh, i, j } of this.map) mesh.morphTargetInfluences[i] = f[j];
    this.view.render();
    // what the face shows, read back from its morph targets (the tests: it moves mid-sentence)
    const st = window.animemeDemo.stream;
    if (st) {
      let s = 0;
      for (const { mesh, i } of this.map) s += mesh.morphTargetInfluences[i];
      st.faceMin = Math.min(st.faceMin ?? s, s);
      st.faceMax = Math.max(st.faceMax ?? s, s);
    }
    if (this.plot.data) this.plot.setTime(t);
  }

  /** The curves received so far (their time axis grows as frames arrive). */
  plotFrames() {
    const times = this.frames.map((_, k) => k / FPS);
    if (times.length > 1) this.plot.set({ times, values: this.frames, n: this.channels.length, names: this.channels });
  }
}

/**
 * Stream `text` word by word; `onEvent` sees every state change (the tests and the page log).
 * Returns a promise of the summary {words, framesBeforeLastWord, frames}.
 */
function run(panel, text, status) {
  const words = text.split(/\s+/).filter(Boolean);
  const st = { words: words.length, sent: 0, frames: 0, framesBeforeLastWord: null, firstFrameAtWord: null, state: 'open' };
  window.animemeDemo.stream = st;
  panel.frames = [];
  panel.t0 = null;
  return new Promise((resolve, reject) => {
    const ws = new WebSocket(streamUrl());
    const show = () => {
      panel.log.textContent = `words sent ${st.sent}/${st.words} · frames received ${st.frames} (${(st.frames / FPS).toFixed(2)} s)`;
      status(`Streaming: ${panel.log.textContent}`);
    };
    ws.onopen = async () => {
      const key = getApiKey();
      ws.send(JSON.stringify({ type: 'start', model: MODEL, fps: FPS, lookahead_ms: LOOKAHEAD_MS, ...SENDING_RULE, method: 'cstv', channels: 'model', blinks: null, ...(key ? { api_key: key } : {}) }));
      for (const w of words) {
        ws.send(JSON.stringify({ type: 'text', text: w }));
        st.sent += 1;
        show();
        await new Promise((r) => setTimeout(r, WORD_GAP_MS));
      }
      st.framesBeforeLastWord = st.frames;
      ws.send(JSON.stringify({ type: 'end' }));
    };
    ws.onmessage = (ev) => {
      const m = JSON.parse(ev.data);
      if (m.type === 'frames') {
        if (m.channels) panel.bind(m.channels);
        for (const f of m.frames) panel.frames.push(f);
        if (st.firstFrameAtWord === null) st.firstFrameAtWord = st.sent;
        st.frames = panel.frames.length;
        panel.plotFrames();
        if (panel.t0 === null) panel.t0 = performance.now();
        show();
      } else if (m.type === 'done') {
        st.state = 'done';
        resolve(st);
      } else if (m.type === 'error') {
        st.state = 'error';
        reject(new Error(`${m.error.type}: ${m.error.message}`));
      }
    };
    ws.onerror = () => reject(new Error('the stream socket failed'));
    ws.onclose = (ev) => { if (st.state === 'open') reject(new Error(`the stream closed (${ev.code})`)); };
  });
}

/** Add the Stream button to the form and the streaming panel to the stage. */
export function setupStreaming({ form, status, showError }) {
  const button = document.createElement('button');
  button.type = 'button';
  button.id = 'stream';
  button.textContent = 'Stream';
  button.title = 'Send the sentence word by word over WS /v1/stream: the face moves as the words arrive';
  form.appendChild(button);
  let panel = null;
  const tick = () => {
    if (panel && panel.t0 !== null) panel.pose((performance.now() - panel.t0) / 1000);
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  button.addEventListener('click', async () => {
    const text = form.querySelector('#text').value.trim();
    if (!text) return showError('Type a sentence first.');
    button.disabled = true;
    try {
      if (!panel) panel = new StreamPanel(document.querySelector('#stage'));
      await panel.ready();
      const st = await run(panel, text, status);
      panel.sub.textContent = `${st.frames} frames · the first after word ${st.firstFrameAtWord} of ${st.words}`;
    } catch (e) {
      window.animemeDemo.stream = { ...(window.animemeDemo.stream || {}), state: 'error', error: e.message };
      showError(`Streaming: ${e.message}`);
    } finally {
      button.disabled = false;
    }
  });
}
