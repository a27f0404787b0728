// A face that stays alive between and after lines: idle blinks at a natural rate (about 17 a
// minute, each closing and reopening in ~130 ms, as the service's default blink_rate) and a slight
// sway of the head. Deterministic in the idle time, so a screenshot or a test sees the same face.

const BLINK_EVERY_S = 3.5;   // mean interval (17 a minute)
const CLOSE_S = 0.05;
const OPEN_S = 0.08;

/** A blink interval's jitter in [-0.4, 0.4] of the mean, from its index (no Math.random). */
function jitter(k) {
  const x = Math.sin(12.9898 * (k + 1)) * 43758.5453;
  return 0.8 * (x - Math.floor(x)) - 0.4;
}

/** Eyelid closure in [0, 1] at `s` seconds of idle (the first blink comes after ~1.5 s). */
export function idleBlink(s) {
  let start = 1.5;
  for (let k = 0; start <= s; k += 1) {
    const d = s - start;
    if (d < CLOSE_S) return Math.sin((0.5 * Math.PI * d) / CLOSE_S) ** 2;
    if (d < CLOSE_S + OPEN_S) return Math.cos((0.5 * Math.PI * (d - CLOSE_S)) / OPEN_S) ** 2;
    start += BLINK_EVERY_S * (1 + jitter(k));
  }
  return 0;
}

/** A slight head sway (radians: yaw, pitch) at time `t`, always on, a few degrees at most. */
export function idleSway(t) {
  return { yaw: 0.03 * Math.sin(0.5 * t) + 0.012 * Math.sin(1.3 * t + 0.7), pitch: 0.015 * Math.sin(0.37 * t + 1.0) };
}
