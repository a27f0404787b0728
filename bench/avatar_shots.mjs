// Screenshots of an ARKit-named head on the demo page at given times, and the head's morph
// influences there. Usage: node bench/avatar_shots.mjs URL HEAD.glb SENTENCE TIMES.json OUT_DIR TAG
// TIMES.json: {"name": seconds, ...}. Prints {name: influences per morph mesh} as JSON.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

const [url, head, sentence, timesJson, outDir, tag] = process.argv.slice(2);
const times = JSON.parse(fs.readFileSync(timesJson, 'utf8'));
fs.mkdirSync(outDir, { recursive: true });
const context = await chromium.launchPersistentContext(fs.mkdtempSync(path.join(os.tmpdir(), 'animeme-shots-')), {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1200, height: 900 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--autoplay-policy=no-user-gesture-required'],
});
const page = await context.newPage();
const waitState = (states, ms) => page.waitForFunction((s) => window.animemeDemo && s.includes(window.animemeDemo.state), states, { timeout: ms });
await page.goto(url);
await waitState(['ready'], 60000);
await page.selectOption('#avatar-drive', 'arkit');
await page.fill('#text', sentence);
await page.setInputFiles('#avatar-file', head);
await waitState(['done', 'error'], 120000);
const out = { error: await page.evaluate(() => window.animemeDemo.lastError), frames: {} };
for (const [name, t] of Object.entries(times)) {
  await page.evaluate((t) => { window.animemeDemo.clock.t = t; }, t);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  out.frames[name] = await page.evaluate(() => window.animemeDemo.influences('avatar'));
  await page.locator('#view-avatar .gl').screenshot({ path: path.join(outDir, `${tag}-${name}.png`) });
}
out.targets = await page.evaluate(() => window.animemeDemo.avatar.targets);
console.log(JSON.stringify(out));
await context.close();
