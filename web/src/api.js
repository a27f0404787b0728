// The HTTP side of the demo: calls to the animeme REST API (docs: issue 4, openapi/openapi.json),
// and the wording of its errors for a person. Nothing here touches the page or three.js.

export class ApiError extends Error {
  constructor(message, { status = 0, detail = null } = {}) {
    super(message);
    this.name = 'ApiError';
    this.status = status;
    this.detail = detail;
  }
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** The message a person reads for a FastAPI-style error body (string, list of pydantic errors, or object). */
export function describeErrorBody(body) {
  if (body == null) return '';
  if (typeof body === 'string') return body;
  const d = body.detail ?? body.error ?? body.message ?? body;
  if (typeof d === 'string') return d;
  if (Array.isArray(d)) {
    return d
      .map((e) => {
        if (typeof e === 'string') return e;
        const loc = Array.isArray(e.loc) ? e.loc.filter((p) => p !== 'body').join('.') : '';
        return loc ? `${loc}: ${e.msg ?? JSON.stringify(e)}` : e.msg ?? JSON.stringify(e);
      })
      .join('; ');
  }
  if (typeof d === 'object') {
    if (typeof d.message === 'string') return d.message;
    if (typeof d.detail === 'string') return d.detail;
    return JSON.stringify(d);
  }
  return String(d);
}

async function errorFrom(res, what) {
  let text = '';
  try {
    text = await res.text();
  } catch (_) {
    /* the body is gone; the status alone will do */
  }
  let message = text;
  let detail = null;
  try {
    detail = JSON.parse(text);
    message = describeErrorBody(detail);
  } catch (_) {
    /* not JSON: keep the text */
  }
  if (!message) message = res.statusText || 'no details given';
  const kind = res.status === 401
    ? 'the service needs an API key (enter one under “API key”)'
    : res.status === 403
      ? 'this API key lacks the scope for that'
    : res.status === 404
      ? 'not found'
      : res.status === 413 || res.status === 429
        ? 'a limit was hit'
        : res.status >= 500
          ? 'the service failed'
          : 'the service rejected the request';
  return new ApiError(`${what}: ${kind} (HTTP ${res.status}): ${message}`, { status: res.status, detail });
}

let apiKey = '';

/** Send `X-API-Key` with every request (a service with ANIMEME_API_KEYS set needs one). */
export function setApiKey(key) {
  apiKey = (key || '').trim();
}

/** The key set by setApiKey ('' for none): the streaming socket sends it in `start`. */
export function getApiKey() {
  return apiKey;
}

async function call(url, init, what) {
  let res;
  const headers = { ...(init && init.headers), ...(apiKey ? { 'x-api-key': apiKey } : {}) };
  try {
    res = await fetch(url, { ...init, headers });
  } catch (e) {
    throw new ApiError(`${what}: could not reach the animeme service (${e.message}). Is \`animeme serve\` running?`);
  }
  return res;
}

/** GET /v1/models, normalised to [{id, name, version, kind, channels, methods, isDefault}]. */
export async function listModels() {
  const res = await call('/v1/models', { headers: { accept: 'application/json' } }, 'Listing models');
  if (!res.ok) throw await errorFrom(res, 'Listing models');
  const body = await res.json();
  const rows = Array.isArray(body) ? body : body.models ?? body.items ?? body.versions ?? [];
  const defaultRef = Array.isArray(body) ? null : body.default ?? null;
  return rows.map((m) => {
    const name = m.name ?? m.id ?? String(m);
    const version = m.version ?? null;
    const methods = m.methods
      ?? (m.lam && typeof m.lam === 'object' ? Object.keys(m.lam) : null)
      ?? (m.evaluation && m.evaluation.methods ? Object.keys(m.evaluation.methods) : null);
    return {
      name,
      version,
      ref: name,
      kind: m.kind ?? null,
      channels: m.channels ?? null,
      methods: methods && methods.length ? methods : null,
      isDefault: Boolean(m.default || m.is_default || (defaultRef && (defaultRef === name || defaultRef === `${name}@${version}`))),
      aliases: m.aliases ?? [],
    };
  });
}

/** What the page has done with the API (read by the tests through window.animemeDemo). */
export const stats = { jobsFollowed: 0 };

/** Wait for a 202'd job at `location` (GET /v1/jobs/{id}) and return the Response of its result. */
async function followJob(location, what, onProgress) {
  const started = performance.now();
  stats.jobsFollowed += 1;
  for (;;) {
    const res = await call(location, { headers: { accept: 'application/json' } }, what);
    if (!res.ok) throw await errorFrom(res, what);
    const job = await res.json();
    if (onProgress) onProgress(job);
    if (job.status === 'succeeded') {
      const out = await call(job.result_url || `${location.replace(/\/$/, '')}/result`, {}, what);
      if (!out.ok) throw await errorFrom(out, what);
      return out;
    }
    if (job.status === 'failed') {
      throw new ApiError(`${what}: the job failed: ${describeErrorBody(job.error) || 'no reason given'}`, { detail: job });
    }
    if (performance.now() - started > 120000) throw new ApiError(`${what}: gave up waiting for job ${location} after 2 minutes`);
    await sleep(250);
  }
}

/**
 * POST /v1/synthesize. `request` is {text} or {phonemes}, plus model, method, fps, output.
 * Returns {kind: "json", json} or {kind: "binary", bytes: ArrayBuffer, contentType, headers}.
 */
export async function synthesize(request, { what = 'Synthesis', onProgress, audio = null } = {}) {
  const init = audio ? { method: 'POST', headers: { accept: '*/*' }, body: voiceForm(request, audio) } : {
    method: 'POST',
    headers: { 'content-type': 'application/json', accept: '*/*' },
    body: JSON.stringify(request),
  };
  let res = await call('/v1/synthesize', init, what);
  if (res.status === 202) {
    const location = res.headers.get('location');
    if (!location) throw new ApiError(`${what}: the service queued the job but gave no Location to follow`);
    res = await followJob(location, what, onProgress);
  } else if (!res.ok) {
    throw await errorFrom(res, what);
  }
  const contentType = res.headers.get('content-type') || '';
  if (contentType.includes('json')) return { kind: 'json', json: await res.json(), headers: res.headers };
  return { kind: 'binary', bytes: await res.arrayBuffer(), contentType, headers: res.headers };
}

/** A voice line's multipart form: the file part `audio`, the request's fields as form fields. */
function voiceForm(request, audio) {
  const form = new FormData();
  form.append('audio', audio.file, audio.name || 'line');
  for (const [k, v] of Object.entries(request)) if (v !== undefined && v !== null && v !== '') form.append(k, String(v));
  return form;
}

const OPUS = typeof Audio !== 'undefined' && new Audio().canPlayType('audio/ogg; codecs="opus"') !== '';

/**
 * GET /v1/speech: the speech of `text` (the audio the text path timed its phones with), as
 * Ogg Opus where the browser plays it (a tenth of the WAV), else WAV. Returns {url (blob:),
 * bytes, path (the engine)}.
 */
export async function fetchSpeech(text, { voice = 'en-us' } = {}) {
  const q = new URLSearchParams({ text, voice, format: OPUS ? 'opus' : 'wav' });
  const res = await call(`/v1/speech?${q}`, {}, 'Speech audio');
  if (!res.ok) throw await errorFrom(res, 'Speech audio');
  const blob = await res.blob();
  return { url: URL.createObjectURL(blob), bytes: blob.size, path: res.headers.get('x-animeme-text-path') };
}

/** The `asset.extras` of a GLB (the service's: model, method, fps, phonemes, text_path...). */
export function glbExtras(bytes) {
  const view = new DataView(bytes);
  if (bytes.byteLength < 20 || view.getUint32(0, true) !== 0x46546c67) throw new ApiError('The service answered a GLB request with bytes that are not a GLB');
  const length = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(new Uint8Array(bytes, 20, length)));
  return (json.asset && json.asset.extras) || {};
}

const b64ToBytes = (b64) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));

/** The GLB bytes of a synthesize() answer: a binary body, or base64 in a JSON field. */
export function glbBytesOf(answer) {
  if (answer.kind === 'binary') return answer.bytes;
  const j = answer.json;
  const b64 = j.glb ?? j.glb_base64 ?? j.data ?? (j.result && (j.result.glb ?? j.result.glb_base64));
  if (typeof b64 === 'string') return b64ToBytes(b64.replace(/^data:[^,]*,/, '')).buffer;
  throw new ApiError('The service answered a GLB request with JSON that holds no GLB');
}

/**
 * Find the synthesised speech in a curves answer (issue 5: "a job artefact URL or base64").
 * Returns {url} (a playable URL: data:, blob: or http) or null when the answer carries none.
 */
export function audioOf(json, headers) {
  const fromHeader = headers && (headers.get('x-animeme-audio-url') || headers.get('x-audio-url'));
  if (fromHeader) return { url: fromHeader };
  const candidates = [json.audio, json.speech, json.wav, json.audio_url, json.audio_base64, json.tts && json.tts.audio];
  for (const a of candidates) {
    if (!a) continue;
    if (typeof a === 'string') {
      if (a.startsWith('data:') || a.startsWith('/') || a.startsWith('http')) return { url: a };
      return { url: `data:audio/wav;base64,${a}` };
    }
    if (typeof a === 'object') {
      const url = a.url ?? a.href ?? a.uri;
      if (url) return { url };
      const b64 = a.base64 ?? a.data ?? a.wav_base64 ?? a.wav;
      if (typeof b64 === 'string') return { url: `data:${a.mime ?? a.media_type ?? a.content_type ?? 'audio/wav'};base64,${b64}` };
    }
  }
  return null;
}

/** The phoneme list of a curves answer, in the request's `phonemes` shape, or null. */
export function phonemesOf(json) {
  const segs = json.segments ?? json.phonemes;
  if (!Array.isArray(segs) || !segs.length) return null;
  return segs.map((s) => (Array.isArray(s)
    ? { phoneme: s[0], start: s[1], end: s[2] }
    : { phoneme: s.phoneme ?? s.phone, start: s.start, end: s.end }));
}

/** Curves of a curves answer: {times: Float64Array(T), channels: [C names], values: [T][C]}. */
export function curvesOf(json) {
  // OUT.json (worker.synthesis.Synthesis.to_json): `frames` (T, C) at `fps`, `channels`.
  const values = json.frames ?? json.values ?? (json.curves && json.curves.values) ?? null;
  const channels = json.channels ?? (json.curves && json.curves.channels) ?? null;
  let times = json.times ?? (json.curves && json.curves.times) ?? null;
  if (!values || !channels) throw new ApiError('The curves answer has no `values`/`channels`');
  if (!times) {
    const fps = json.fps ?? 60;
    times = values.map((_, i) => i / fps);
  }
  return { times, channels, values };
}
