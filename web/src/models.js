// The model and method menus, filled from GET /v1/models.

import { listModels } from './api.js';
import { demo, say, showError, ui, words } from './page.js';

export let models = [];

function methodsFor(modelName) {
  const m = models.find((x) => x.name === modelName) ?? models.find((x) => x.isDefault);
  // The API's methods (service/schemas.py `Method`) unless the model lists its own.
  return (m && m.methods) || ['cstv', 'citv', 'flat', 'dominance'];
}

export function fillMethods() {
  const keep = ui.method.value;
  const methods = methodsFor(ui.model.value);
  ui.method.replaceChildren(...methods.map((m) => new Option(m, m)));
  ui.method.value = methods.includes(keep) ? keep : methods.includes('cstv') ? 'cstv' : methods[0];
}

export function isWeightsModel(name) {
  const m = models.find((x) => x.name === name) ?? (name === 'default' ? models.find((x) => x.isDefault) : null);
  return Boolean(m && m.kind === 'weights');
}

export async function loadModels() {
  try {
    models = await listModels();
    demo.models = models;
  } catch (e) {
    showError(`${words(e)}\nThe page will still try the service's default model.`);
    say('Could not list the models.');
    return;
  }
  const names = [...new Set(models.map((m) => m.name))];
  const opts = names.map((n) => {
    const vs = models.filter((m) => m.name === n);
    const latest = vs[vs.length - 1];
    const version = latest.version == null ? null : /^\d+$/.test(String(latest.version)) ? `v${latest.version}` : String(latest.version);
    const bits = [latest.kind, version, vs.some((m) => m.isDefault) ? 'default' : null].filter(Boolean);
    return new Option(bits.length ? `${n} (${bits.join(', ')})` : n, n);
  });
  if (!names.length) {
    say('The service lists no models yet.');
    return;
  }
  ui.model.replaceChildren(...opts);
  const def = models.find((m) => m.isDefault);
  ui.model.value = def ? def.name : names[0];
  fillMethods();
  say(`${names.length} model${names.length === 1 ? '' : 's'} available. Type a sentence (or give a voice line) and press Speak.`);
}
