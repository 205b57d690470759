// The page's state in its URL (?preset=heavy&mass_ratio=150&seed=3): a link reproduces a demo.
// This module only reads and writes the text; the engine checks the physical values (the same
// ranges and one-line messages as `--set` on the command line), its own messages in the
// page's language (i18n.js).
import { LANGUAGES, t } from './i18n.js';

// Keys the page itself checks, with their ranges, from the module's controls table (its pace
// and views); the slider keys are the engine's.
export function pageKeys(controls) {
  return {
    speed: { min: controls.pace.min, max: controls.pace.max, what: t('url.pace_unit') },
    view: { values: controls.views },
    log: { values: ['0', '1'] },
    embed: { values: ['0', '1'] },
    print: { values: ['0', '1'] },
    size: { pattern: /^(\d{2,4})x(\d{2,4})$/ },
    lang: { values: Object.keys(LANGUAGES) },
  };
}

// The query as [key, value] pairs in order, and messages for keys the page does not know.
export function readQuery(search, knownKeys) {
  const params = new URLSearchParams(search);
  const entries = [];
  const messages = [];
  for (const [key, value] of params) {
    if (!knownKeys.includes(key)) {
      messages.push(t('url.unknown', { key, allowed: knownKeys.join(', ') }));
      continue;
    }
    entries.push([key, value]);
  }
  return { entries, messages };
}

// A number from URL text, or a message naming the key (the default is then kept).
export function urlNumber(key, text) {
  const value = Number(text);
  if (text.trim() === '' || !Number.isFinite(value)) return { message: t('url.not_number', { key, text }) };
  return { value };
}

// A page key's value checked against its rule (pageKeys), or a message naming the key and its range.
export function pageValue(rule, key, text) {
  if (rule.values) {
    if (!rule.values.includes(text)) return { message: t('url.not_one_of', { key, text, values: rule.values.join(', ') }) };
    return { value: text };
  }
  if (rule.pattern) {
    const m = rule.pattern.exec(text);
    const w = m ? Number(m[1]) : 0, h = m ? Number(m[2]) : 0;
    if (!m || w < 16 || h < 16 || w > 4096 || h > 4096) return { message: t('url.size_range', { key, text }) };
    return { value: [w, h] };
  }
  const n = urlNumber(key, text);
  if (n.message) return n;
  if (n.value < rule.min || n.value > rule.max) return { message: t('url.out_of_range', { key, text, min: rule.min, max: rule.max, what: rule.what }) };
  return n;
}

// The URL for the current state: only the keys that differ from their defaults.
export function writeQuery(state) {
  const params = new URLSearchParams();
  for (const [key, value] of Object.entries(state)) if (value !== undefined && value !== null) params.set(key, String(value));
  const text = params.toString();
  return text ? `?${text}` : location.pathname;
}
