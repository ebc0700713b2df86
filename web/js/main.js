// glint's web page: the scene being edited, the controls built from the
// server's schema, the live preview and everything around it.
import { SceneSchema } from './schema.js';
import { getAt, setAt, removeAt, clone, tidy, prettyJson } from './scene.js';
import { h, button, FormContext, forgetListSections } from './widgets.js';
import { ErrorSlots } from './errors.js';
import { RenderClient } from './render-client.js';
import { outputSection, shadeModelSection, cameraSection, lightModelSection, lightsSection, fullLight } from './panels.js';
import { objectsSection, materialsSection } from './objects-panel.js';
import { fullCamera, orbit, zoom } from './camera-math.js';
import { drawLights } from './overlay.js';
import { ComparePanel } from './compare.js';
import { JsonPanel } from './json-panel.js';
import { decodePng } from './image-metrics.js';
import { glHints } from './gl-hints.js';
import { showPresetInfo } from './preset-info.js';
import { UrlState, fragmentFor, readLocation } from './url-state.js';
import { drawObjectLabels } from './object-labels.js';
import { plural } from './words.js';
import { ExplainPanel } from './explain-panel.js';

const kFirstPreset = 'sphere';
const kOrbitRadPerImage = Math.PI;   // dragging across the whole image turns the eye half way round
const kKeyStepRad = (5 * Math.PI) / 180;
const kWheelZoomPerPixel = 0.0015;
const kKeyZoom = 0.9;
const kClickSlopPx = 4;  // a press that moves less is a click (explain the pixel), not a drag

const $ = (selector) => document.querySelector(selector);

class App {
  constructor(schema, presets) {
    this.schema = schema;
    this.presets = presets;
    this.scene = {};
    this.current = null;   // the image on screen: {seq, blob, contentType, body, scene, pixels?}
    this.preset = null;    // the preset last loaded: {info (from /v1/presets), body (its scene, as sent)}
    this.url = new UrlState();
    this.restoring = false; // loading what the address says: nothing to write back
    this.errorSlots = new ErrorSlots();
    this.ctx = new FormContext({
      get: (pointer) => getAt(this.scene, pointer),
      set: (pointer, value) => { setAt(this.scene, pointer, value); this.changed(); },
      remove: (pointer) => { removeAt(this.scene, pointer); this.changed(); },
      rebuild: () => { this.buildControls(); this.changed(); },
      errorSlots: this.errorSlots,
    });
    this.ctx.setQuiet = (pointer, value) => setAt(this.scene, pointer, value);
    this.client = new RenderClient({
      onImage: (result) => this.showImage(result),
      onProblem: (result) => this.showProblem(result),
      onBusy: (busy) => this.setBusy(busy),
    });
    this.json = new JsonPanel($('#json-panel'), {
      sceneText: () => prettyJson(this.scene),
      bodyText: () => this.body(),
      applyText: (text) => this.applyText(text),
      origin: location.origin,
    });
    this.explain = new ExplainPanel($('#explain-panel'), {
      scene: () => this.current?.scene,
      camera: (scene) => this.camera(scene),
      size: (scene) => this.size(scene),
      terms: () => this.scene.terms,
      setTerms: (terms) => { if (terms) setAt(this.scene, '/terms', terms); else removeAt(this.scene, '/terms'); this.changed(); },
    });
    this.compare = new ComparePanel($('#compare-panel'), {
      currentScene: () => clone(this.scene),
      currentImage: () => this.current,
      currentPixels: () => this.currentPixels(),
      loadScene: (scene) => this.loadScene(scene),
      renderBlob: (scene) => this.renderBlob(scene),
    });
    this.buildPresets();
    this.wireStage();
  }

  body() { return JSON.stringify(this.scene); }

  /**
   * After any edit: the JSON panel, the GL notes, the preset's highlight, the
   * address (debounced) and a (debounced) render. The lights overlay follows
   * the image, not the edit: it is drawn when the image arrives.
   */
  changed() {
    this.json.refresh();
    this.showHints();
    this.showPreset();
    document.body.dataset.renderState = 'pending';
    this.client.schedule(this.body());
    if (!this.restoring) this.url.schedule(this.fragment());
  }

  /** Is the scene the preset last loaded, unedited? */
  pristine() { return this.preset !== null && this.preset.body === this.body(); }

  fragment() {
    return fragmentFor(this.pristine() ? null : this.scene, this.preset?.info.name, this.pristine());
  }

  showPreset() {
    const pristine = this.pristine();
    document.querySelectorAll('#presets button').forEach((b) =>
      b.setAttribute('aria-pressed', String(pristine && b.dataset.preset === this.preset.info.name)));
    showPresetInfo($('#preset-info'), this.preset?.info, !pristine);
  }

  buildControls() {
    const controls = $('#controls');
    const focusedId = document.activeElement?.id;
    this.ctx.reset();
    // The lecture's subjects first: lights and the light model | shade model and materials;
    // the camera and the output settings after them, folded.
    controls.replaceChildren(
      h('div.controls-column', {},
        lightsSection(this.ctx, this.schema, this.scene),
        lightModelSection(this.ctx, this.schema, this.scene)),
      h('div.controls-column', {},
        shadeModelSection(this.ctx, this.schema, this.scene),
        objectsSection(this.ctx, this.schema, this.scene),
        materialsSection(this.ctx, this.schema, this.scene),
        cameraSection(this.ctx, this.schema, this.scene),
        outputSection(this.ctx, this.schema, this.scene)));
    if (focusedId) document.getElementById(focusedId)?.focus();
    this.hintsShown = null;
    if (this.lastProblem) this.placeErrors(this.lastProblem);
  }

  loadScene(scene) {
    this.scene = scene;
    this.json.dirty = false;
    forgetListSections();
    this.buildControls();
    this.changed();
  }

  /** GL's surprises in this scene: beside their controls, and the bigger ones under the image. */
  showHints() {
    const hints = glHints(this.scene, (i) => this.schema.lightDefaults(i), this.schema.defaults('material'));
    const key = JSON.stringify(hints);
    if (key === this.hintsShown) return;
    this.hintsShown = key;
    document.querySelectorAll('#controls .gl-hint').forEach((p) => p.remove());
    for (const hint of hints) {
      const found = this.errorSlots.find(hint.pointer);
      if (found) found.slot.error.before(h('p.gl-hint', { dataset: { pointer: hint.pointer } }, hint.text));
    }
    const surprises = hints.filter((hint) => hint.surprise);
    const notes = $('#gl-notes');
    notes.hidden = surprises.length === 0;
    notes.replaceChildren(...(surprises.length ? [h('ul', {}, ...surprises.map((hint) => {
      const found = this.errorSlots.find(hint.pointer);
      return h('li', { dataset: { pointer: hint.pointer } }, h('code', {}, hint.pointer), ` ${hint.text} `,
        found ? button('Show control', () => found.slot.focus(), { 'aria-label': `Show the control for ${hint.pointer}` }) : null);
    }))] : []));
  }

  applyText(text) {
    let scene;
    try { scene = JSON.parse(text); } catch (error) { return `Not JSON: ${error.message}`; }
    if (scene === null || typeof scene !== 'object' || Array.isArray(scene)) return 'A scene is a JSON object.';
    this.loadScene(scene);
    return null;
  }

  /** Fetches a preset's scene; null (and a message) when there is none of that name. */
  async presetScene(name) {
    const info = this.presets.find((p) => p.name === name);
    const response = info ? await fetch(info.href ?? `/v1/presets/${encodeURIComponent(name)}`) : null;
    if (!response?.ok) {
      this.showStatus(`Preset ${name}: ${response ? `HTTP ${response.status}` : 'no preset of that name'}`, true);
      return null;
    }
    return { info, scene: await response.json() };
  }

  /** Loads a preset; `history`: 'push' (a click), 'replace' (the first scene) or 'none' (the back button). */
  async loadPreset(name, history = 'push') {
    const found = await this.presetScene(name);
    if (!found) return false;
    this.preset = { info: found.info, body: JSON.stringify(found.scene) };
    this.restoring = history === 'none';
    try { this.loadScene(found.scene); } finally { this.restoring = false; }
    if (history === 'push') this.url.push(this.fragment());
    else if (history === 'replace') this.url.replace(this.fragment());
    return true;
  }

  /** Loads what the address names: a preset, or a scene (edited from a preset, when it says which). */
  async loadLocation(history) {
    const wanted = readLocation();
    if (wanted?.error) this.showStatus(`${wanted.error}: showing the first preset instead`, true);
    if (wanted?.scene) {
      const base = wanted.preset ? await this.presetScene(wanted.preset) : null;
      this.preset = base ? { info: base.info, body: JSON.stringify(base.scene) } : null;
      this.restoring = true;
      try { this.loadScene(wanted.scene); } finally { this.restoring = false; }
      return true;
    }
    if (wanted?.preset && await this.loadPreset(wanted.preset, history)) return true;
    return false;
  }

  buildPresets() {
    $('#presets').replaceChildren(...this.presets.map((preset) =>
      button(preset.title || preset.name, () => this.loadPreset(preset.name),
        { title: preset.description, dataset: { preset: preset.name }, 'aria-pressed': 'false' })));
  }

  async renderBlob(scene) {
    const response = await fetch('/v1/render', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(scene) });
    if (!response.ok) {
      const problem = await response.json().catch(() => ({}));
      throw new Error(problem.detail ?? `HTTP ${response.status}`);
    }
    return response.blob();
  }

  showImage(result) {
    const image = $('#image');
    const old = image.src;
    this.current = { seq: result.seq, blob: result.blob, contentType: result.contentType, body: result.body, scene: JSON.parse(result.body) };
    this.shownBody = result.body;
    this.lastProblem = null;
    this.errorSlots.hide();
    $('#problems').replaceChildren();
    $('#problems').hidden = true;
    $('#stage').classList.remove('stale');
    if (result.contentType.startsWith('image/png')) {
      image.src = URL.createObjectURL(result.blob);
      image.dataset.seq = String(result.seq);
      image.hidden = false;
      $('#no-preview').hidden = true;
    } else {
      image.hidden = true;
      const link = $('#no-preview a');
      link.href = URL.createObjectURL(result.blob);
      $('#no-preview').hidden = false;
    }
    if (old) setTimeout(() => URL.revokeObjectURL(old), 0);
    this.showStats(result);
    this.explain.syncTerms();
    this.compare.update();
    this.json.rendered(result.body, null);
    this.drawOverlay();
    image.decode?.().then(() => this.drawOverlay()).catch(() => {});
  }

  showStats(result) {
    const timing = result.timings.filter((t) => t.dur !== undefined)
      .map((t) => h('span.timing', { dataset: { name: t.name } }, `${t.name} ${t.dur.toFixed(1)} ms`));
    const cache = result.timings.find((t) => t.name === 'cache');
    $('#stats').replaceChildren(
      h('span', { id: 'triangles' }, plural(Number(result.triangles ?? 0), 'triangle')),
      ...timing,
      cache ? h('span.timing', { dataset: { name: 'cache' } }, `cache ${cache.desc}`) : null,
      h('span.timing', {}, `round trip ${result.elapsedMs.toFixed(0)} ms`));
    $('#stats').title = 'from the response\'s Server-Timing and X-Glint-Triangles headers';
  }

  showProblem(result) {
    const problem = result.problem;
    this.lastProblem = problem;
    this.shownBody = result.body;
    $('#stage').classList.add('stale');
    this.placeErrors(problem);
    if (problem.code === 'malformed_json') this.json.showSyntaxError(problem);
    this.json.rendered(result.body, problem);
  }

  placeErrors(problem) {
    const placed = this.errorSlots.show(problem.errors ?? []);
    const list = $('#problems');
    list.hidden = false;
    list.replaceChildren(
      h('p', {}, h('strong', {}, problem.title ?? 'Error'), ` — ${problem.detail ?? ''} `, h('em', {}, 'The image shows the last valid scene.')),
      h('ul', {}, ...placed.map(({ error, focus }) => h('li', {},
        h('code', {}, error.pointer || '/'), ` ${error.code}: ${error.message} `,
        focus ? button('Show control', focus, { 'aria-label': `Show the control for ${error.pointer}` }) : null))));
  }

  setBusy(busy) {
    $('#stage').classList.toggle('busy', busy);
    document.body.dataset.renderState = busy ? 'busy' : this.client.pendingBody !== null ? 'pending' : 'idle';
  }

  showStatus(text, isError) {
    $('#stats').replaceChildren(h(isError ? 'strong.error' : 'span', {}, text));
  }

  async currentPixels() {
    const current = this.current;
    if (!current) throw new Error('no image');
    current.pixels ??= await decodePng(current.blob);
    return current.pixels;
  }

  size(scene = this.scene) {
    return { width: scene.width ?? this.schema.sceneLeaf('width').default,
      height: scene.height ?? this.schema.sceneLeaf('height').default };
  }

  camera(scene = this.scene) { return fullCamera(scene.camera, this.schema.defaults('camera')); }

  /** The lights and the objects' labels of the scene the image on screen shows (not of a later edit the server refused). */
  drawOverlay() {
    const canvas = $('#overlay');
    const image = $('#image');
    const scene = this.current?.scene;
    const show = $('#show-lights').checked && !image.hidden && scene !== undefined;
    canvas.hidden = !show;
    if (!scene) return;
    this.explain.drawVectors($('#explain-vectors'), { width: image.clientWidth || this.size(scene).width, height: image.clientHeight || this.size(scene).height });
    const { width, height } = this.size(scene);
    try {
      drawObjectLabels($('#labels'), { scene, camera: this.camera(scene), width, height,
        defaultShininess: this.schema.defaults('material').shininess, radiusOf: (object) => this.radiusOf(object) });
      if (!show) return;
      const lights = (scene.lights ?? [{}]).map((light, i) => fullLight(this.schema, light, i));
      drawLights(canvas, { width: image.clientWidth || width, height: image.clientHeight || height },
        { camera: this.camera(scene), width, height, lights });
    } catch (error) {
      console.warn('lights overlay:', error);
    }
  }

  /** How far an object reaches from its origin before its transform: its radius or size. */
  radiusOf(object) {
    for (const key of ['radius', 'outerRadius', 'size', 'base'])
      if (typeof object[key] === 'number') return object[key];
    const leaf = (key) => this.schema.objectLeaf(object.shape, key).default;
    return leaf('radius') ?? leaf('outerRadius') ?? leaf('size') ?? 1;
  }

  /** Orbit by dragging, zoom with the wheel, both also from the keyboard. */
  wireStage() {
    const stage = $('#stage');
    let drag = null;
    const apply = (camera) => {
      for (const [key, value] of Object.entries(camera)) setAt(this.scene, `/camera/${key}`, Array.isArray(value) ? value.map((x) => tidy(x)) : tidy(value));
      this.ctx.refreshAll();
      this.changed();
    };
    stage.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      stage.setPointerCapture(e.pointerId);
      drag = { x: e.clientX, y: e.clientY, camera: this.camera(), moved: 0 };
      e.preventDefault();
    });
    stage.addEventListener('pointermove', (e) => {
      if (!drag) return;
      drag.moved = Math.max(drag.moved, Math.hypot(e.clientX - drag.x, e.clientY - drag.y));
      if (drag.moved < kClickSlopPx) return;  // not yet a drag: may be a click
      const rect = stage.getBoundingClientRect();
      const yaw = (-(e.clientX - drag.x) / rect.width) * kOrbitRadPerImage;
      const pitch = ((e.clientY - drag.y) / rect.height) * kOrbitRadPerImage;
      apply({ eye: orbit(drag.camera, yaw, pitch) });
    });
    const end = () => { drag = null; };
    stage.addEventListener('pointerup', (e) => {
      // A click (no drag) explains the pixel under it.
      if (drag && drag.moved < kClickSlopPx && this.current?.scene && !$('#image').hidden) {
        const rect = $('#image').getBoundingClientRect();
        const { width, height } = this.size(this.current.scene);
        const x = Math.floor(((e.clientX - rect.left) / rect.width) * width);
        const y = Math.floor(((e.clientY - rect.top) / rect.height) * height);
        if (x >= 0 && y >= 0 && x < width && y < height)
          this.explain.explainAt(x, y).then(() => this.drawOverlay()).catch((error) => console.warn('explain:', error));
      }
      end();
    });
    stage.addEventListener('pointercancel', end);
    stage.addEventListener('wheel', (e) => {
      e.preventDefault();
      apply(zoom(this.camera(), Math.exp(e.deltaY * kWheelZoomPerPixel)));
    }, { passive: false });
    stage.addEventListener('keydown', (e) => {
      const camera = this.camera();
      const moves = {
        ArrowLeft: () => ({ eye: orbit(camera, kKeyStepRad, 0) }), ArrowRight: () => ({ eye: orbit(camera, -kKeyStepRad, 0) }),
        ArrowUp: () => ({ eye: orbit(camera, 0, kKeyStepRad) }), ArrowDown: () => ({ eye: orbit(camera, 0, -kKeyStepRad) }),
        '+': () => zoom(camera, kKeyZoom), '=': () => zoom(camera, kKeyZoom), '-': () => zoom(camera, 1 / kKeyZoom),
      };
      if (!moves[e.key]) return;
      e.preventDefault();
      apply(moves[e.key]());
    });
    $('#show-lights').addEventListener('change', () => this.drawOverlay());
    new ResizeObserver(() => this.drawOverlay()).observe($('#image'));
  }
}

async function start() {
  try {
    const [schema, presets] = await Promise.all([
      SceneSchema.load(),
      fetch('/v1/presets').then((r) => (r.ok ? r.json() : [])),
    ]);
    const app = new App(schema, presets);
    window.glint = app;  // for the console and the end-to-end tests
    window.addEventListener('popstate', () => { app.url.cancel(); app.loadLocation('none'); });
    if (await app.loadLocation('replace')) return;
    if (presets.some((p) => p.name === kFirstPreset)) await app.loadPreset(kFirstPreset, 'replace');
    else app.loadScene({ objects: [{ shape: schema.shapes()[0] }] });
  } catch (error) {
    document.body.dataset.renderState = 'failed';
    $('#stats').textContent = `The page could not start: ${error.message}`;
    throw error;
  }
}

start();
