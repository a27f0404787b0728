// Drive the demo page in real headless Chromium (Debian's /usr/bin/chromium through
// playwright-core; no browser download) and print one JSON object of observations on stdout.
// Usage: node tests/demo/drive.mjs URL AVATARS.json ARTIFACT_DIR
// AVATARS.json: {"main": path, "long": sentence, "others": {file name: path}}: the main avatar is
// dropped and watched while it speaks; the others (compressed, viseme-only, VRM) are dropped one
// after the other and their bound curves scrubbed.
// The assertions live in tests/demo/test_demo_page.py; this script only looks and records.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

const [url, avatarsJson, artifacts] = process.argv.slice(2);
const avatars = JSON.parse(fs.readFileSync(avatarsJson, 'utf8'));
fs.mkdirSync(artifacts, { recursive: true });
const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'animeme-chromium-'));
const out = { phases: {}, console: [], pageErrors: [], failedRequests: [] };
let phase = 'load';
const started = Date.now();
out.timing = {};
const mark = (name) => {
  out.timing[phase] = (Date.now() - started) / 1000;
  phase = name;
};

const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1400, height: 900 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});

// Sample morph-target influences in the page on every animation frame while it plays.
// Returns [{t, v: {panelKey: [[...influences per mesh]]}}] and the final state.
async function sampleWhilePlaying(page, keys, maxMs = 15000) {
  return page.evaluate(async ({ keys, maxMs }) => {
    const d = window.animemeDemo;
    const t0 = performance.now();
    while (d.state !== 'playing') {
      if (d.state === 'error' || performance.now() - t0 > maxMs) return { state: d.state, error: d.lastError, samples: [] };
      await new Promise((r) => setTimeout(r, 20));
    }
    const samples = [];
    while (d.state === 'playing' && performance.now() - t0 < maxMs) {
      await new Promise((r) => requestAnimationFrame(r));
      const v = {};
      for (const k of keys) v[k] = d.influences(k);
      samples.push({ t: d.clock.t, v });
    }
    return { state: d.state, error: d.lastError, clockSource: d.clock.source, samples };
  }, { keys, maxMs });
}

// How much each panel's influences varied over the samples: max over targets of (max - min).
function spread(samples, key) {
  let best = 0;
  const rows = samples.map((s) => (s.v[key] || []).flat());
  if (!rows.length || !rows[0].length) return 0;
  for (let i = 0; i < rows[0].length; i++) {
    const col = rows.map((r) => r[i]);
    best = Math.max(best, Math.max(...col) - Math.min(...col));
  }
  return best;
}

const summary = (res, keys) => ({
  state: res.state,
  error: res.error,
  clockSource: res.clockSource,
  n: res.samples.length,
  tLast: res.samples.length ? res.samples[res.samples.length - 1].t : null,
  distinct: Object.fromEntries(keys.map((k) => [k, new Set(res.samples.map((s) => JSON.stringify(s.v[k]))).size])),
  spread: Object.fromEntries(keys.map((k) => [k, spread(res.samples, k)])),
});

try {
  const page = await context.newPage();
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') out.console.push({ phase, type: m.type(), text: m.text() });
  });
  page.on('pageerror', (e) => out.pageErrors.push({ phase, text: String(e) }));
  page.on('requestfailed', (r) => out.failedRequests.push({ phase, url: r.url(), error: r.failure() && r.failure().errorText }));

  // 1. Load: the model list arrives and the page says it is ready.
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => window.animemeDemo && window.animemeDemo.state !== 'starting', null, { timeout: 20000 });
  out.phases.load = await page.evaluate(() => ({
    state: window.animemeDemo.state,
    error: window.animemeDemo.lastError,
    models: [...document.querySelectorAll('#model option')].map((o) => o.value),
    methods: [...document.querySelectorAll('#method option')].map((o) => o.value),
    status: document.querySelector('#status').textContent,
  }));

  // 2. Speak: one face, its weights animation moves, the curves are drawn.
  mark('speak');
  await page.fill('#text', "Don't be afraid, the bear is friendly.");
  await page.click('#speak');
  const speak = await sampleWhilePlaying(page, ['a']);
  out.phases.speak = summary(speak, ['a']);
  out.phases.speak.audioNote = await page.textContent('#audio-note');
  out.phases.speak.durations = await page.evaluate(() => ({
    audio: document.querySelector('#audio').duration || null,
    face: window.animemeDemo.panels.a.view.duration,
  }));
  out.phases.speak.glbHref = await page.getAttribute('#dl-glb', 'href');
  out.phases.speak.targetCount = await page.evaluate(() => window.animemeDemo.influences('a').flat().length);
  out.phases.speak.curvesInk = await page.evaluate(() => {
    const c = document.querySelector('#view-a canvas.curves');
    const px = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let lit = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i] + px[i + 1] + px[i + 2] > 300) lit += 1;
    return lit;
  });
  // The CSV download: a real file with a header row and one row per frame.
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), page.click('#dl-csv')]);
  const csvPath = path.join(artifacts, 'demo.csv');
  await download.saveAs(csvPath);
  const csv = fs.readFileSync(csvPath, 'utf8').trim().split('\n');
  out.phases.speak.csv = { rows: csv.length, header: csv[0].slice(0, 200) };
  out.phases.speak.error = await page.evaluate(() => window.animemeDemo.lastError);

  // 3. Side by side: cstv and flat on the same sentence.
  mark('compare');
  await page.check('#compare');
  await page.click('#speak');
  const compare = await sampleWhilePlaying(page, ['a', 'b']);
  out.phases.compare = summary(compare, ['a', 'b']);
  out.phases.compare.titles = await page.evaluate(() => [...document.querySelectorAll('.view:not([hidden]) .title')].map((e) => e.textContent));
  // cstv and flat are different methods: their poses should differ somewhere during the utterance.
  out.phases.compare.maxDiff = Math.max(0, ...compare.samples.map((s) => {
    const a = (s.v.a || []).flat();
    const b = (s.v.b || []).flat();
    return Math.max(0, ...a.map((x, i) => Math.abs(x - (b[i] ?? 0))));
  }));

  // 4. Drop files onto the page (real drop events carrying a File): two wrong ones, then the avatar.
  const drop = (b64, name, type) => page.evaluate(async ({ b64, name, type }) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const file = new File([bytes], name, { type });
    const dt = new DataTransfer();
    dt.items.add(file);
    const target = document.querySelector('#drop');
    for (const t of ['dragenter', 'dragover', 'drop']) {
      target.dispatchEvent(new DragEvent(t, { bubbles: true, cancelable: true, dataTransfer: dt }));
    }
  }, { b64, name, type });
  const lastError = () => page.evaluate(() => window.animemeDemo.lastError);
  mark('bad-drop');
  out.phases.badDrop = {};
  await drop(Buffer.from('not a model').toString('base64'), 'notes.txt', 'text/plain');
  await page.waitForFunction(() => window.animemeDemo.lastError, null, { timeout: 10000 });
  out.phases.badDrop.txt = await lastError();
  await drop(Buffer.from('glTF but not really').toString('base64'), 'broken.glb', 'model/gltf-binary');
  await page.waitForFunction(() => (window.animemeDemo.lastError || '').includes('broken.glb'), null, { timeout: 10000 });
  out.phases.badDrop.glb = await lastError();

  mark('avatar');
  await drop(fs.readFileSync(avatars.main).toString('base64'), 'my-avatar.glb', 'model/gltf-binary');
  await page.waitForFunction(() => window.animemeDemo.avatar.name === 'my-avatar.glb', null, { timeout: 20000 });
  // Sample the avatar by target name, mid-playback take the screenshot.
  const avatar = await page.evaluate(async () => {
    const d = window.animemeDemo;
    const t0 = performance.now();
    while (d.state !== 'playing' && performance.now() - t0 < 30000) {
      if (d.state === 'error') return { state: d.state, error: d.lastError, samples: [] };
      await new Promise((r) => setTimeout(r, 20));
    }
    // Every morph mesh of the avatar, its targets keyed "node/target".
    const view = d.panels.avatar.view;
    const keyed = view.meshes.flatMap((m) => Object.entries(m.morphTargetDictionary).map(([n, i]) => [`${m.name}/${n}`, m, i]));
    const names = keyed.map(([k]) => k);
    const samples = [];
    while (d.state === 'playing' && performance.now() - t0 < 30000) {
      await new Promise((r) => requestAnimationFrame(r));
      samples.push({ t: d.clock.t, byName: Object.fromEntries(keyed.map(([k, m, i]) => [k, m.morphTargetInfluences[i]])) });
    }
    return { state: d.state, error: d.lastError, names, matched: d.avatar.matched, channels: d.avatar.channels, unmatched: d.avatar.unmatched, mode: d.avatar.mode, via: d.avatar.via, samples };
  });
  const ranges = {};
  for (const n of avatar.names || []) {
    const col = avatar.samples.map((s) => s.byName[n]);
    ranges[n] = col.length ? Math.max(...col) - Math.min(...col) : 0;
  }
  out.phases.avatar = { state: avatar.state, error: avatar.error, names: avatar.names, matched: avatar.matched, channels: avatar.channels, unmatched: avatar.unmatched, mode: avatar.mode, via: avatar.via, n: avatar.samples.length, ranges };

  // A screenshot of all three faces mid-sentence: replay and grab it near the middle.
  mark('screenshot');
  await page.click('#replay');
  await page.waitForFunction(() => window.animemeDemo.state === 'playing' && window.animemeDemo.clock.t > 0.6, null, { timeout: 20000 });
  await page.screenshot({ path: path.join(artifacts, 'demo.png'), fullPage: true });
  await page.waitForFunction(() => window.animemeDemo.state !== 'playing', null, { timeout: 20000 });

  // The page's avatar controls on a long sentence (so that it has blinks): each change asks the
  // service for the avatar's curves again; the bound curves are scrubbed over their whole length.
  const drives = () => page.evaluate(() => window.animemeDemo.avatarDrives);
  const afterDrive = async (before, timeout = 60000) => {
    await page.waitForFunction((n) => {
      const d = window.animemeDemo;
      return d.state === 'error' || (d.avatarDrives > n && d.state === 'playing');
    }, before, { timeout });
    return scrub();
  };
  const scrub = () => page.evaluate(() => {
    const d = window.animemeDemo;
    const view = d.panels.avatar.view;
    const keyed = view.meshes.flatMap((m) => Object.entries(m.morphTargetDictionary).map(([n, i]) => [`${m.name}/${n}`, m, i]));
    const max = {};
    const min = {};
    const N = 600;
    for (let s = 0; s <= N; s++) {
      view.setTime((view.duration * s) / N);
      for (const [k, m, i] of keyed) {
        const v = m.morphTargetInfluences[i];
        max[k] = Math.max(max[k] ?? -Infinity, v);
        min[k] = Math.min(min[k] ?? Infinity, v);
      }
    }
    const map = view.meshes[0].material && view.meshes[0].material.map;
    return {
      state: d.state, error: d.lastError, name: d.avatar.name, mode: d.avatar.mode, via: d.avatar.via,
      matched: d.avatar.matched, channels: d.avatar.channels, targets: d.avatar.targets,
      expressions: d.avatar.expressions, extensions: d.avatar.extensions, duration: view.duration, max, min,
      texture: map ? { compressed: Boolean(map.isCompressedTexture), width: map.image && map.image.width, mipmaps: map.mipmaps ? map.mipmaps.length : 0 } : null,
      sub: document.querySelector('#view-avatar .sub').textContent,
    };
  });
  mark('controls');
  out.phases.controls = {};
  let n0 = await drives();
  await page.fill('#text', avatars.long);
  await page.click('#speak');
  out.phases.controls.auto = await afterDrive(n0);
  n0 = await drives();
  await page.selectOption('#avatar-drive', 'arkit');
  out.phases.controls.arkit = await afterDrive(n0);
  n0 = await drives();
  await page.evaluate(() => {
    const el = document.querySelector('#intensity');
    el.value = '0.5';
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
  });
  out.phases.controls.half = await afterDrive(n0);
  out.phases.controls.half.label = await page.textContent('#intensity-value');
  n0 = await drives();
  await page.evaluate(() => {
    document.querySelector('#intensity').value = '1';
  });
  await page.uncheck('#blinks');
  out.phases.controls.noBlinks = await afterDrive(n0);
  n0 = await drives();
  await page.check('#blinks');
  await afterDrive(n0);
  n0 = await drives();
  await page.selectOption('#avatar-drive', 'auto');
  await afterDrive(n0);

  // Other avatars, dropped one after the other on the same sentence: compressed, viseme-only, VRM.
  mark('avatars');
  out.phases.avatars = {};
  for (const [name, file] of Object.entries(avatars.others)) {
    n0 = await drives();
    await drop(fs.readFileSync(file).toString('base64'), name, 'model/gltf-binary');
    try {
      await page.waitForFunction(({ name, n }) => {
        const d = window.animemeDemo;
        return (d.state === 'error' && (d.lastError || '').includes(name)) || (d.avatar.name === name && d.avatarDrives > n && d.state === 'playing');
      }, { name, n: n0 }, { timeout: 60000 });
      out.phases.avatars[name] = await page.evaluate(() => window.animemeDemo.state) === 'error'
        ? { state: 'error', error: await lastError() }
        : await scrub();
    } catch (e) {
      out.phases.avatars[name] = { state: 'timeout', error: String(e), lastError: await lastError() };
    }
    if (/ktx2|vrm1/.test(name)) await page.locator('#view-avatar').screenshot({ path: path.join(artifacts, `avatar-${name}.png`) });
  }

  // 5. An API error is shown in words: an unknown model.
  mark('error');
  await page.uncheck('#compare');
  await page.evaluate(() => {
    const sel = document.querySelector('#model');
    sel.add(new Option('no-such-model', 'no-such-model'));
    sel.value = 'no-such-model';
  });
  await page.click('#speak');
  await page.waitForFunction(() => window.animemeDemo.state === 'error', null, { timeout: 20000 });
  out.phases.error = await page.evaluate(() => ({
    shown: !document.querySelector('#error').hidden,
    text: document.querySelector('#error').textContent,
  }));
  await page.screenshot({ path: path.join(artifacts, 'demo-error.png') });

  // 6. Through the job queue: `?wait_s=0` makes every request a job (202, then polling).
  mark('queue');
  await page.goto(`${url}?wait_s=0`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.animemeDemo && window.animemeDemo.state === 'ready', null, { timeout: 20000 });
  await page.fill('#text', 'Hello world.');
  await page.click('#speak');
  const queued = await sampleWhilePlaying(page, ['a'], 60000);
  out.phases.queue = summary(queued, ['a']);
  out.phases.queue.jobsFollowed = await page.evaluate(() => window.animemeDemo.api.jobsFollowed);
} catch (e) {
  out.crash = String(e && e.stack ? e.stack : e);
} finally {
  mark('end');
  await context.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
process.stdout.write(JSON.stringify(out));
