// The demo page with a voice line, a full-body avatar and the points model's plot, in real
// headless Chromium; prints one JSON object of observations (tests/demo/test_voice_line.py
// asserts). Usage: node tests/demo/voice_line.mjs URL FIXTURES.json ARTIFACT_DIR
// FIXTURES.json: {"wav": path, "transcript": text, "body": path to a full-body avatar GLB,
// "head": {"centre": [x, y, z], "radius": m}, "hands": [[x, y, z], ...]}.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

const [url, fixturesJson, artifacts] = process.argv.slice(2);
const fx = JSON.parse(fs.readFileSync(fixturesJson, 'utf8'));
fs.mkdirSync(artifacts, { recursive: true });
const out = { phases: {}, pageErrors: [], console: [] };
const context = await chromium.launchPersistentContext(fs.mkdtempSync(path.join(os.tmpdir(), 'animeme-voice-')), {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1400, height: 900 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--autoplay-policy=no-user-gesture-required'],
});

// Every request the page makes and the bytes of each answer, per phase.
let requests = [];
function watch(page) {
  page.on('request', (r) => requests.push({ method: r.method(), url: r.url(), type: r.headers()['content-type'] || '', body: r.postData() ? r.postData().length : 0, req: r }));
  page.on('pageerror', (e) => out.pageErrors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') out.console.push(m.text()); });
}
async function settle() {
  const seen = [];
  for (const r of requests) {
    const res = await r.req.response();
    const sizes = res ? await r.req.sizes().catch(() => null) : null;
    const post = r.type.includes('json') && r.req.postData() ? JSON.parse(r.req.postData()) : null;
    seen.push({ method: r.method, path: new URL(r.url).pathname + new URL(r.url).search.slice(0, 40), type: r.type.split(';')[0], status: res ? res.status() : null,
      output: post ? post.output : null, has: post ? Object.keys(post).sort() : null, bytes: sizes ? sizes.responseBodySize : null });
  }
  requests = [];
  return seen;
}

// Sample the influences of the given panels on every animation frame while the page plays.
const sample = (page, keys) => page.evaluate(async (keys) => {
  const d = window.animemeDemo;
  const t0 = performance.now();
  while (d.state !== 'playing') {
    if (d.state === 'error' || performance.now() - t0 > 60000) return { state: d.state, error: d.lastError };
    await new Promise((r) => setTimeout(r, 20));
  }
  const rows = [];
  let audioMax = 0;
  while (d.state === 'playing' && performance.now() - t0 < 90000) {
    await new Promise((r) => requestAnimationFrame(r));
    rows.push(keys.map((k) => d.influences(k).flat()));
    audioMax = Math.max(audioMax, document.querySelector('#audio').currentTime);
  }
  const spread = keys.map((_, j) => {
    let best = 0;
    const n = rows.length ? rows[0][j].length : 0;
    for (let i = 0; i < n; i++) {
      const col = rows.map((r) => r[j][i]);
      best = Math.max(best, Math.max(...col) - Math.min(...col));
    }
    return best;
  });
  const audio = document.querySelector('#audio');
  return { state: d.state, error: d.lastError, n: rows.length, spread: Object.fromEntries(keys.map((k, j) => [k, spread[j]])),
    clockSource: d.clock.source, audioSrc: audio.src.slice(0, 5), audioMax, audioDuration: audio.duration,
    faceDuration: d.panels.a.view.duration, note: document.querySelector('#audio-note').textContent };
}, keys);

try {
  const page = await context.newPage();
  watch(page);
  await page.goto(url);
  await page.waitForFunction(() => window.animemeDemo && window.animemeDemo.state === 'ready', null, { timeout: 30000 });
  await page.selectOption('#model', 'grid-s1-arkit');
  await settle();

  // 1. A typed sentence: the GLB and GET /v1/speech, no curves reply.
  await page.click('#speak');
  out.phases.text = await sample(page, ['a']);
  out.phases.text.requests = await settle();

  // 2. A voice line dropped on the page, with its transcript, side by side.
  const wav = fs.readFileSync(fx.wav).toString('base64');
  await page.evaluate(({ wav }) => {
    const file = new File([Uint8Array.from(atob(wav), (c) => c.charCodeAt(0))], 'line.wav', { type: 'audio/wav' });
    const dt = new DataTransfer();
    dt.items.add(file);
    for (const t of ['dragenter', 'dragover', 'drop']) document.querySelector('#drop').dispatchEvent(new DragEvent(t, { bubbles: true, cancelable: true, dataTransfer: dt }));
  }, { wav });
  await page.waitForFunction(() => window.animemeDemo.voiceLine === 'line.wav', null, { timeout: 10000 });
  await page.fill('#transcript', fx.transcript);
  await page.check('#compare');
  await page.click('#speak');
  out.phases.voice = await sample(page, ['a', 'b']);
  out.phases.voice.requests = await settle();
  out.phases.voice.textDisabled = await page.isDisabled('#text');

  // 3. A full-body avatar: the camera frames its head; it speaks the voice line.
  await page.uncheck('#compare');
  await page.setInputFiles('#avatar-file', fx.body);
  out.phases.body = await sample(page, ['avatar']);
  out.phases.body.requests = await settle();
  const cam = await page.evaluate(() => {
    const c = window.animemeDemo.panels.avatar.view.camera;
    c.updateMatrixWorld();
    return { view: c.matrixWorldInverse.elements, proj: c.projectionMatrix.elements };
  });
  const ndc = ([x, y, z]) => {
    const m = (e, v) => [0, 1, 2, 3].map((r) => e[r] * v[0] + e[4 + r] * v[1] + e[8 + r] * v[2] + e[12 + r] * v[3]);
    const p = m(cam.proj, m(cam.view, [x, y, z, 1]));
    return [p[0] / p[3], p[1] / p[3]];
  };
  const [cx, cy, cz] = fx.head.centre;
  out.phases.body.ndc = { centre: ndc(fx.head.centre), top: ndc([cx, cy + fx.head.radius, cz]), chin: ndc([cx, cy - fx.head.radius, cz]), hands: fx.hands.map(ndc) };
  await page.locator('#view-avatar .gl').screenshot({ path: path.join(artifacts, 'full-body.png') });

  // 4. The points model: its plot's legend in words, not basis0..22.
  await page.click('#voice-clear');
  await page.selectOption('#model', 'grid-s1');
  await page.click('#speak');
  out.phases.points = await sample(page, ['a']);
  out.phases.points.requests = await settle();
  out.phases.points.legend = await page.evaluate(() => {
    const p = window.animemeDemo.panels.a.plot.data;
    return p.shown.map((r) => p.names[r.i]);
  });
  await page.locator('#view-a').screenshot({ path: path.join(artifacts, 'points-legend.png') });
  await context.close();

  // 5. Recording: Chromium's fake microphone plays the WAV; 2.5 s are recorded (MediaRecorder),
  // spoken without a transcript (phone recognition), and played back as the page's audio.
  const mic = await chromium.launchPersistentContext(fs.mkdtempSync(path.join(os.tmpdir(), 'animeme-mic-')), {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1400, height: 900 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--autoplay-policy=no-user-gesture-required',
      '--use-fake-ui-for-media-stream', '--use-fake-device-for-media-stream', `--use-file-for-fake-audio-capture=${fx.wav}`],
  });
  const rec = await mic.newPage();
  watch(rec);
  await rec.goto(url);
  await rec.waitForFunction(() => window.animemeDemo && window.animemeDemo.state === 'ready', null, { timeout: 30000 });
  await rec.selectOption('#model', 'grid-s1-arkit');
  await rec.click('#record');
  await rec.waitForFunction(() => document.querySelector('#record').textContent.includes('Stop'), null, { timeout: 10000 });
  await rec.waitForTimeout(2500);
  await rec.click('#record');
  await rec.waitForFunction(() => window.animemeDemo.voiceLine, null, { timeout: 10000 });
  const recorded = await rec.evaluate(() => window.animemeDemo.voiceLine);
  await settle();
  await rec.click('#speak');
  out.phases.record = await sample(rec, ['a']);
  out.phases.record.line = recorded;
  out.phases.record.requests = await settle();
  await mic.close();
} catch (e) {
  out.crash = String(e.stack || e);
}
console.log(JSON.stringify(out));
