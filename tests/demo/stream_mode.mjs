// The demo's streaming mode in real headless Chromium: press Stream, watch the frames arrive
// while the words are still being sent, take a screenshot mid-sentence, wait for the end.
// Usage: node tests/demo/stream_mode.mjs URL ARTIFACT_DIR [API_KEY]  -> one JSON object on stdout
// (the key as a user types it into the page: the tab's sessionStorage, before the page loads).
// The assertions live in tests/demo/test_stream_mode.py.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

const [url, artifacts, apiKey] = process.argv.slice(2);
fs.mkdirSync(artifacts, { recursive: true });
const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'animeme-chromium-'));
const out = { console: [], pageErrors: [] };
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1400, height: 900 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  if (apiKey) await context.addInitScript((k) => sessionStorage.setItem('animeme-api-key', k), apiKey);
  const page = context.pages()[0] || await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') out.console.push(m.text()); });
  page.on('pageerror', (e) => out.pageErrors.push(String(e)));
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => window.animemeDemo && window.animemeDemo.state === 'ready', null, { timeout: 60000 });
  await page.fill('#text', 'Streaming lets the face move while the sentence is still arriving.');
  await page.click('#stream');
  // mid-sentence: frames have arrived and words are still to be sent
  await page.waitForFunction(() => {
    const s = window.animemeDemo.stream;
    return s && s.frames > 30 && s.sent >= s.words / 2 && s.sent < s.words;
  }, null, { timeout: 60000, polling: 20 });
  out.mid = await page.evaluate(() => {
    const s = window.animemeDemo.stream;
    const fig = document.querySelector('#view-stream');
    return { ...s, caption: fig && fig.querySelector('.stream-log').textContent };
  });
  await page.waitForTimeout(150);
  await page.screenshot({ path: path.join(artifacts, 'streaming.png') });
  await page.waitForFunction(() => ['done', 'error'].includes(window.animemeDemo.stream.state), null, { timeout: 60000 });
  out.end = await page.evaluate(() => ({ ...window.animemeDemo.stream, error: window.animemeDemo.lastError }));
} catch (e) {
  out.failure = String(e);
  const page = context.pages()[0];
  if (page) out.atFailure = await page.evaluate(() => ({ state: window.animemeDemo && window.animemeDemo.state, stream: window.animemeDemo && window.animemeDemo.stream, error: window.animemeDemo && window.animemeDemo.lastError, status: document.querySelector('#status').textContent })).catch((x) => String(x));
} finally {
  await context.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
process.stdout.write(JSON.stringify(out));
