// The scene in the address bar: #preset=NAME while a preset is unchanged,
// #preset=NAME&scene=<the JSON> once it is edited (so a reload still says
// which preset it came from), #scene=<the JSON> for any other scene; the JSON
// is percent-encoded only where a fragment needs it (so
// braces, brackets, commas and colons stay readable). Shareable, kept on
// reload, and the back button steps through edits: a change after a pause is
// a new history entry, a change within a burst (a slider drag) replaces it.

export const kUrlDebounceMs = 250;   // quiet time before the address is written
export const kBurstMs = 1000;        // writes closer together than this are one history entry

// What a fragment may hold raw (RFC 3986 pchar / "/" / "?", plus what
// browsers leave alone in a fragment: { } [ ] |), less what URLSearchParams
// reads as syntax (& = +); anything else is escaped.
const kRaw = /[A-Za-z0-9\-._~!$'()*,;:@/?{}[\]|]/;

export function encodeFragmentText(text) {
  let out = '';
  for (const ch of text) out += kRaw.test(ch) ? ch : encodeURIComponent(ch);
  return out;
}

/** The fragment for a scene, edited from `presetName` unless `pristine` (then the name alone says it). */
export function fragmentFor(scene, presetName, pristine) {
  const preset = presetName ? `preset=${encodeURIComponent(presetName)}` : '';
  if (preset && pristine) return `#${preset}`;
  return `#${preset ? `${preset}&` : ''}scene=${encodeFragmentText(JSON.stringify(scene))}`;
}

/**
 * What the address asks for: {preset}, {scene}, {error} or null. Reads the
 * fragment, and also ?scene= and ?preset= (the server's own GET /v1/render form).
 */
export function readLocation(loc = window.location) {
  const params = new URLSearchParams(loc.hash.replace(/^#/, ''));
  const query = new URLSearchParams(loc.search);
  const preset = params.get('preset') ?? query.get('preset');
  const text = params.get('scene') ?? query.get('scene');
  if (text !== null) {
    try {
      const scene = JSON.parse(text);
      if (scene === null || typeof scene !== 'object' || Array.isArray(scene)) return { error: 'the scene in the address is not a JSON object' };
      return preset ? { scene, preset } : { scene };
    } catch (error) {
      return { error: `the scene in the address is not JSON: ${error.message}` };
    }
  }
  return preset ? { preset } : null;
}

export class UrlState {
  constructor(history = window.history, loc = window.location) {
    this.history = history;
    this.location = loc;
    this.timer = null;
    this.lastWrite = -Infinity;
    this.pending = null;
  }

  /** Writes the fragment soon (debounced): a new entry after a pause, else replacing the current one. */
  schedule(fragment) {
    this.pending = fragment;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.flush(), kUrlDebounceMs);
  }

  flush() {
    clearTimeout(this.timer);
    const fragment = this.pending;
    this.pending = null;
    if (fragment === null || fragment === this.location.hash) return;
    const now = performance.now();
    const url = this.location.pathname + fragment;
    if (now - this.lastWrite < kBurstMs || this.location.hash === '') this.history.replaceState(null, '', url);
    else this.history.pushState(null, '', url);
    this.lastWrite = now;
  }

  /** A discrete step (a preset chosen): its own history entry, now. */
  push(fragment) {
    clearTimeout(this.timer);
    this.pending = null;
    if (fragment === this.location.hash) return;
    const url = this.location.pathname + fragment;
    if (this.location.hash === '') this.history.replaceState(null, '', url);
    else this.history.pushState(null, '', url);
    this.lastWrite = -Infinity;  // the next edit is a new entry
  }

  /** The first scene: what the address says now, without a new entry. */
  replace(fragment) {
    clearTimeout(this.timer);
    this.pending = null;
    if (fragment !== this.location.hash) this.history.replaceState(null, '', this.location.pathname + fragment);
    this.lastWrite = -Infinity;
  }

  /** Forgets a pending write (the address was just read back: popstate). */
  cancel() { clearTimeout(this.timer); this.pending = null; }
}
