// The page's clock: the <audio> element's currentTime while the speech plays, else a timer;
// every animation frame poses each shown face (and its plot) at the clock's time, and after a
// line the faces idle (blinks, a slight sway) instead of freezing on their last frame.

import { demo, panels, ui } from './page.js';

export const clock = {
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

/** Stop playing (a new request is on its way). */
export function stop() {
  clock.playing = false;
  ui.audio.pause();
}

/** Play the shown faces from 0, on `audioUrl`'s clock when the browser plays it. */
export async function play(audioUrl) {
  const views = activeViews();
  clock.duration = Math.max(0, ...views.map((p) => p.view.duration));
  clock.audio = null;
  demo.clock.source = 'timer';
  if (audioUrl) {
    if (ui.audio.src !== audioUrl) ui.audio.src = audioUrl;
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

export function startClock() {
  requestAnimationFrame(tick);
}
