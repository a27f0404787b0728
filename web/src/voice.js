// A voice line for the page: an audio file dropped or picked (WAV, MP3, OGG, FLAC, M4A, WebM),
// or recorded from the microphone (MediaRecorder), with an optional transcript. While a line
// is set, Speak animates it (the service aligns it with the transcript, or recognises its
// phones) and plays it as its own audio; clearing it goes back to the typed sentence.

const AUDIO_EXT = /\.(wav|wave|mp3|ogg|oga|opus|flac|m4a|aac|webm)$/i;

/** Whether a dropped file is a voice line (an avatar is a .glb/.vrm; the rest is refused). */
export const isAudioFile = (file) => AUDIO_EXT.test(file.name) || /^audio\//.test(file.type || '');

let line = null; // {file: Blob with a name, url: object URL, label, recorded}
let recorder = null;
let els = null;
let onChange = () => {};

function show() {
  els.name.textContent = line ? `${line.label}${line.recorded ? ' (recorded)' : ''}` : 'none: the sentence above is spoken';
  els.clear.hidden = !line;
  els.record.textContent = recorder ? '■ Stop' : '● Record';
  els.text.disabled = Boolean(line);
  onChange(line);
}

/** Use `file` (a File or a named Blob) as the voice line. */
export function setVoiceLine(file, { recorded = false } = {}) {
  if (line) URL.revokeObjectURL(line.url);
  const name = file.name || `recording.${/ogg/.test(file.type) ? 'ogg' : 'webm'}`;
  line = { file, name, url: URL.createObjectURL(file), label: name, recorded };
  show();
}

export function clearVoiceLine() {
  if (line) URL.revokeObjectURL(line.url);
  line = null;
  show();
}

/** The current line and its transcript ('' when none was typed), or null. */
export function voiceLine() {
  return line ? { ...line, transcript: els.transcript.value.trim() } : null;
}

async function toggleRecording(showError) {
  if (recorder) {
    recorder.stop();
    return;
  }
  if (!navigator.mediaDevices || typeof MediaRecorder === 'undefined') {
    showError('This browser cannot record here (recording needs https or localhost, and MediaRecorder). Pick or drop an audio file instead.');
    return;
  }
  let stream;
  try {
    stream = await navigator.mediaDevices.getUserMedia({ audio: true });
  } catch (e) {
    showError(`The microphone could not be opened (${e.message}). Pick or drop an audio file instead.`);
    return;
  }
  const chunks = [];
  recorder = new MediaRecorder(stream);
  recorder.addEventListener('dataavailable', (e) => { if (e.data.size) chunks.push(e.data); });
  recorder.addEventListener('stop', () => {
    for (const t of stream.getTracks()) t.stop();
    const type = recorder.mimeType || 'audio/webm';
    recorder = null;
    if (chunks.length) setVoiceLine(new Blob(chunks, { type }), { recorded: true });
    else show();
  });
  recorder.start();
  show();
}

/** Wire the voice-line controls; `changed(line)` is called whenever the line changes. */
export function setupVoice(elements, { changed, showError }) {
  els = elements;
  onChange = changed;
  els.file.addEventListener('change', () => {
    if (els.file.files[0]) setVoiceLine(els.file.files[0]);
    els.file.value = '';
  });
  els.clear.addEventListener('click', clearVoiceLine);
  els.record.addEventListener('click', () => toggleRecording(showError));
  show();
}
