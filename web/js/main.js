// glint's web page: the scene being edited, the controls built from the
// server's schema, the live preview and everything around it.
import { SceneSchema } from './schema.js';
import { getAt, setAt, removeAt, clone, tidy, prettyJson } from './scene.js';
import { h, button, FormContext } from './widgets.js';
import { ErrorSlots } from './errors.js';
import { RenderClient } from './render-client.js';
import { imageSection, cameraSection, lightModelSection, lightsSection, fullLight } from './panels.js';
import { objectsSection, materialsSection } from './objects-panel.js';
import { fullCamera, orbit, zoom } from './camera-math.js';
import { drawLights } from './overlay.js';
import { ComparePanel } from './compare.js';
import { JsonPanel } from './json-panel.js';
import { decodePng } from './image-metrics.js';

const kFirstPreset = 'sphere';
const kOrbitRadPerImage = Math.PI;   // dragging across the whole image turns the eye half way round
const kKeyStepRad = (5 * Math.PI) / 180;
const kWheelZoomPerPixel = 0.0015;
const kKeyZoom = 0.9;

const $ = (selector) => document.querySelector(selector);

class App {
  constructor(schema, presets) {
    this.schema = schema;
    this.presets = presets;
    this.scene = {};
    this.current = null;   // the image on screen: {seq, blob, contentType, pixels?}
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

  /** After any edit: the JSON panel, the lights overlay and a (debounced) render. */
  changed() {
    this.json.refresh();
    this.drawOverlay();
    document.body.dataset.renderState = 'pending';
    this.client.schedule(this.body());
  }

  buildControls() {
    const controls = $('#controls');
    const focusedId = document.activeElement?.id;
    this.ctx.reset();
    controls.replaceChildren(
      imageSection(this.ctx, this.schema, this.scene),
      cameraSection(this.ctx, this.schema, this.scene),
      lightModelSection(this.ctx, this.schema, this.scene),
      lightsSection(this.ctx, this.schema, this.scene),
      objectsSection(this.ctx, this.schema, this.scene),
      materialsSection(this.ctx, this.schema, this.scene));
    if (focusedId) document.getElementById(focusedId)?.focus();
    if (this.lastProblem) this.placeErrors(this.lastProblem);
  }

  loadScene(scene) {
    this.scene = scene;
    this.json.dirty = false;
    this.buildControls();
    this.changed();
  }

  applyText(text) {
    let scene;
    try { scene = JSON.parse(text); } catch (error) { return `Not JSON: ${error.message}`; }
    if (scene === null || typeof scene !== 'object' || Array.isArray(scene)) return 'A scene is a JSON object.';
    this.loadScene(scene);
    return null;
  }

  async loadPreset(name) {
    const response = await fetch(`/v1/presets/${encodeURIComponent(name)}`);
    if (!response.ok) return this.showStatus(`Preset ${name}: HTTP ${response.status}`, true);
    this.loadScene(await response.json());
    document.querySelectorAll('#presets button').forEach((b) => b.setAttribute('aria-pressed', String(b.dataset.preset === name)));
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
    this.current = { seq: result.seq, blob: result.blob, contentType: result.contentType, body: result.body };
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
    this.compare.update();
    image.decode?.().then(() => this.drawOverlay()).catch(() => {});
  }

  showStats(result) {
    const timing = result.timings.filter((t) => t.dur !== undefined)
      .map((t) => h('span.timing', { dataset: { name: t.name } }, `${t.name} ${t.dur.toFixed(1)} ms`));
    const cache = result.timings.find((t) => t.name === 'cache');
    $('#stats').replaceChildren(
      h('span', { id: 'triangles' }, `${Number(result.triangles ?? 0).toLocaleString('en')} triangles`),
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

  size() {
    return { width: this.scene.width ?? this.schema.sceneLeaf('width').default,
      height: this.scene.height ?? this.schema.sceneLeaf('height').default };
  }

  camera() { return fullCamera(this.scene.camera, this.schema.defaults('camera')); }

  drawOverlay() {
    const canvas = $('#overlay');
    const image = $('#image');
    const show = $('#show-lights').checked && !image.hidden;
    canvas.hidden = !show;
    if (!show) return;
    const { width, height } = this.size();
    const lights = (this.scene.lights ?? [{}]).map((light, i) => fullLight(this.schema, light, i));
    try {
      drawLights(canvas, { width: image.clientWidth || width, height: image.clientHeight || height },
        { camera: this.camera(), width, height, lights });
    } catch (error) {
      console.warn('lights overlay:', error);
    }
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
      drag = { x: e.clientX, y: e.clientY, camera: this.camera() };
      e.preventDefault();
    });
    stage.addEventListener('pointermove', (e) => {
      if (!drag) return;
      const rect = stage.getBoundingClientRect();
      const yaw = (-(e.clientX - drag.x) / rect.width) * kOrbitRadPerImage;
      const pitch = ((e.clientY - drag.y) / rect.height) * kOrbitRadPerImage;
      apply({ eye: orbit(drag.camera, yaw, pitch) });
    });
    const end = () => { drag = null; };
    stage.addEventListener('pointerup', end);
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
    if (presets.some((p) => p.name === kFirstPreset)) await app.loadPreset(kFirstPreset);
    else app.loadScene({ objects: [{ shape: schema.shapes()[0] }] });
  } catch (error) {
    document.body.dataset.renderState = 'failed';
    $('#stats').textContent = `The page could not start: ${error.message}`;
    throw error;
  }
}

start();
