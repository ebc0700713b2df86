// Live preview requests: debounced (with a maximum wait, so a long drag still
// updates), the stale request aborted, and a sequence number on every
// request so that an older image never replaces a newer one.

// Exported for the end-to-end tests, which derive their request counts from them.
export const kDebounceMs = 30;     // quiet time after the last change
export const kMinMaxWaitMs = 80;   // during a continuous drag, at least one request this often…
const kMaxWaitFactor = 1.2;        // …or every 1.2 renders, whichever is longer

/** "parse;dur=0.2, render;dur=3.1, cache;desc=miss" → [{name, dur, desc}] */
function parseServerTiming(header) {
  if (!header) return [];
  return header.split(',').map((entry) => {
    const [name, ...params] = entry.trim().split(';');
    const metric = { name: name.trim() };
    for (const param of params) {
      const [key, value = ''] = param.trim().split('=');
      metric[key] = key === 'dur' ? Number(value) : value.replace(/^"|"$/g, '');
    }
    return metric;
  }).filter((m) => m.name);
}

export class RenderClient {
  /**
   * @param {{onImage: Function, onProblem: Function, onBusy: Function, fetchImpl?: Function}} handlers
   * onImage({seq, blob, bytes, timings, triangles, ...}) runs only for a result newer than any shown.
   */
  constructor(handlers) {
    this.handlers = handlers;
    this.fetch = handlers.fetchImpl ?? ((...args) => fetch(...args));
    this.seq = 0;           // last request number handed out
    this.shownSeq = 0;      // newest result (image or problem) shown
    this.inFlight = new Map(); // seq → AbortController
    this.timer = null;
    this.firstPending = 0;  // when the oldest unsent change was made
    this.lastRenderMs = 0;
    this.pendingBody = null;
    this.aborted = 0;
  }

  /** Asks for a render of `body` soon; many calls in a row give few requests. */
  schedule(body) {
    this.pendingBody = body;
    const now = performance.now();
    if (!this.firstPending) this.firstPending = now;
    clearTimeout(this.timer);
    const maxWait = Math.max(kMinMaxWaitMs, this.lastRenderMs * kMaxWaitFactor);
    const wait = now - this.firstPending >= maxWait ? 0 : kDebounceMs;
    this.timer = setTimeout(() => this.flush(), wait);
  }

  /** Sends the pending body now. */
  flush() {
    clearTimeout(this.timer);
    this.firstPending = 0;
    if (this.pendingBody === null) return Promise.resolve();
    const body = this.pendingBody;
    this.pendingBody = null;
    return this.send(body);
  }

  async send(body) {
    const seq = ++this.seq;
    // Every request still in flight is for an older scene: abort it.
    for (const [old, controller] of this.inFlight) if (old < seq) { controller.abort(); this.aborted++; }
    const controller = new AbortController();
    this.inFlight.set(seq, controller);
    this.handlers.onBusy?.(true);
    const started = performance.now();
    try {
      const response = await this.fetch('/v1/render', {
        method: 'POST', headers: { 'Content-Type': 'application/json' }, body, signal: controller.signal,
      });
      const result = {
        seq, body, status: response.status, elapsedMs: performance.now() - started,
        timings: parseServerTiming(response.headers.get('Server-Timing')),
        triangles: response.headers.get('X-Glint-Triangles'),
        requestId: response.headers.get('X-Request-Id'),
        contentType: response.headers.get('Content-Type') ?? '',
      };
      if (response.ok) {
        result.blob = await response.blob();
        this.lastRenderMs = result.elapsedMs;
      } else {
        result.problem = await readProblem(response);
      }
      if (seq < this.shownSeq) return;  // a newer result is already on screen
      this.shownSeq = seq;
      if (result.blob) this.handlers.onImage(result);
      else this.handlers.onProblem(result);
    } catch (error) {
      if (error.name === 'AbortError') return;
      if (seq < this.shownSeq) return;
      this.shownSeq = seq;
      this.handlers.onProblem({ seq, body, problem: { title: 'Request failed', detail: String(error.message ?? error), errors: [] } });
    } finally {
      this.inFlight.delete(seq);
      if (this.inFlight.size === 0) this.handlers.onBusy?.(false);
    }
  }
}

async function readProblem(response) {
  const text = await response.text();
  try {
    const problem = JSON.parse(text);
    if (!Array.isArray(problem.errors)) problem.errors = [];
    return problem;
  } catch {
    return { title: `HTTP ${response.status}`, status: response.status, detail: text.slice(0, 500), errors: [] };
  }
}
