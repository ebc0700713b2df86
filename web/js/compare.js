// Saved states (kept in localStorage) and the comparison of one of them with
// the current image: side by side, a difference view computed here from the
// two PNGs, and idiff-style metrics as the server's POST /v1/compare gives
// them. Like materialTutor's "save".
import { h, button, uid } from './widgets.js';
import { compareImages, differenceImage, decodePng, kThresholds } from './image-metrics.js';

const kStorageKey = 'glint.savedStates.v1';

class SavedStates {
  constructor(storage = window.localStorage) { this.storage = storage; }
  list() {
    try { return JSON.parse(this.storage.getItem(kStorageKey) ?? '[]'); } catch { return []; }
  }
  write(list) { this.storage.setItem(kStorageKey, JSON.stringify(list)); }
  add(name, scene) {
    const state = { id: `${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 7)}`,
      name, savedAt: new Date().toISOString(), scene };
    this.write([...this.list(), state]);
    return state;
  }
  remove(id) { this.write(this.list().filter((s) => s.id !== id)); }
  get(id) { return this.list().find((s) => s.id === id); }
}

const kDiffModes = [
  { value: 'abs:1', label: '|a − b|' }, { value: 'abs:8', label: '|a − b| × 8' }, { value: 'abs:32', label: '|a − b| × 32' },
  ...kThresholds.map((t) => ({ value: `threshold:${t}`, label: `pixels off by > ${t}` })),
];

export class ComparePanel {
  /**
   * @param root the panel's element
   * @param app {currentScene(): object, currentImage(): {blob, data?} | null, loadScene(scene), renderBlob(scene): Promise<Blob>}
   */
  constructor(root, app) {
    this.root = root;
    this.app = app;
    this.states = new SavedStates();
    this.active = null;   // {state, blob, data}
    this.updateSeq = 0;   // the newest update(): an older one's server answer is dropped
    this.build();
    this.refreshList();
  }

  build() {
    const nameId = uid();
    this.nameInput = h('input', { type: 'text', id: nameId, placeholder: 'e.g. shininess 20' });
    this.saveButton = button('Save state', () => this.save());
    this.nameInput.addEventListener('keydown', (e) => { if (e.key === 'Enter') this.save(); });
    this.list = h('ul.saved-list', { 'aria-label': 'saved states' });
    this.modeSelect = h('select', { id: uid() }, ...kDiffModes.map((m) => h('option', { value: m.value }, m.label)));
    this.modeSelect.addEventListener('change', () => this.update());
    this.currentCanvas = h('canvas.current-canvas', { role: 'img', 'aria-label': 'the current image' });
    this.savedImage = h('img.saved-image', { alt: 'the saved state\'s image' });
    this.diffCanvas = h('canvas.diff-canvas', { role: 'img', 'aria-label': 'difference between the current and the saved image' });
    this.metrics = h('table.metrics', {});
    this.message = h('p.compare-message', { role: 'status' });
    this.view = h('div.compare-view', { hidden: true },
      h('div.compare-head', {}, h('strong.compare-title', {}), button('Close', () => this.close(), { 'aria-label': 'Close the comparison' })),
      h('div.compare-images', {},
        h('figure', {}, this.currentCanvas, h('figcaption', {}, 'current')),
        h('figure', {}, this.savedImage, h('figcaption', {}, 'saved')),
        h('figure', {}, this.diffCanvas, h('figcaption', {}, h('label', { for: this.modeSelect.id }, 'difference: '), this.modeSelect))),
      this.message, this.metrics);
    this.root.append(
      h('div.save-row', {}, h('label', { for: nameId }, 'Name'), this.nameInput, this.saveButton),
      this.list, this.view);
  }

  save() {
    const name = this.nameInput.value.trim() || `state ${this.states.list().length + 1}`;
    this.states.add(name, this.app.currentScene());
    this.nameInput.value = '';
    this.refreshList();
  }

  refreshList() {
    this.list.replaceChildren(...this.states.list().map((state) => h('li', { dataset: { id: state.id } },
      h('span.saved-name', {}, state.name),
      h('time', { datetime: state.savedAt }, new Date(state.savedAt).toLocaleTimeString()),
      button('Compare', () => this.open(state.id), { 'aria-label': `Compare with ${state.name}` }),
      button('Load', () => this.app.loadScene(structuredClone(state.scene)), { 'aria-label': `Load ${state.name}` }),
      button('Delete', () => { this.states.remove(state.id); if (this.active?.state.id === state.id) this.close(); this.refreshList(); },
        { 'aria-label': `Delete ${state.name}` }))));
    if (!this.list.children.length) this.list.append(h('li.empty', {}, 'No saved states yet.'));
  }

  async open(id) {
    const state = this.states.get(id);
    if (!state) return;
    this.view.hidden = false;
    this.view.querySelector('.compare-title').textContent = `Current vs "${state.name}"`;
    this.message.textContent = 'Rendering the saved state…';
    try {
      const blob = await this.app.renderBlob({ ...state.scene, format: 'png' });
      if (this.savedImage.src) URL.revokeObjectURL(this.savedImage.src);
      this.savedImage.src = URL.createObjectURL(blob);
      this.active = { state, blob, data: await decodePng(blob) };
      await this.update();
    } catch (error) {
      this.message.textContent = `The saved state could not be rendered: ${error.message}`;
    }
  }

  close() {
    this.active = null;
    this.view.hidden = true;
  }

  /** Recomputes the difference and metrics against the current image (called on every new image). */
  async update() {
    if (!this.active) return;
    const current = this.app.currentImage();
    if (!current) { this.message.textContent = 'No current image yet.'; return; }
    let data;
    try { data = await this.app.currentPixels(); } catch (error) {
      this.message.textContent = `The current image cannot be decoded here (${current.contentType}): ${error.message}`;
      return;
    }
    const seq = ++this.updateSeq;
    const metrics = compareImages(data, this.active.data);
    if (!metrics.sameSize) {
      this.message.textContent = `Sizes differ: current ${metrics.sizes[0].join('×')}, saved ${metrics.sizes[1].join('×')}; nothing to compare.`;
      this.metrics.replaceChildren();
      return;
    }
    this.currentCanvas.width = data.width;
    this.currentCanvas.height = data.height;
    this.currentCanvas.getContext('2d').putImageData(data, 0, 0);
    const [mode, amount] = this.modeSelect.value.split(':');
    const diff = differenceImage(data, this.active.data, { mode, gain: Number(amount), threshold: Number(amount) });
    this.diffCanvas.width = diff.width;
    this.diffCanvas.height = diff.height;
    this.diffCanvas.getContext('2d').putImageData(diff, 0, 0);
    // The numbers shown are the server's (POST /v1/compare, image error's one
    // definition); the page's own, from the same two PNGs, are kept beside
    // them in data-page-values, where the end-to-end test checks they agree.
    let shown;
    try { shown = await this.serverMetrics(this.active.state.scene); } catch (error) {
      if (seq === this.updateSeq) this.message.textContent = `The server could not compare the images: ${error.message}`;
      return;
    }
    if (seq !== this.updateSeq) return;  // a newer image came meanwhile
    this.message.textContent = shown.maxAbs === 0 ? 'Identical pixels.' : '';
    this.showMetrics(shown);
    this.metrics.dataset.pageValues = JSON.stringify(metrics);
  }

  /** POST /v1/compare of the current scene against the saved one, as PNGs, in the shape compareImages() gives. */
  async serverMetrics(savedScene) {
    const body = JSON.stringify({ a: { ...this.app.currentScene(), format: 'png' }, b: { ...savedScene, format: 'png' } });
    const response = await fetch('/v1/compare', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body });
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    const m = await response.json();
    return {
      sameSize: true, width: m.width, height: m.height,
      maxAbs: m.maxError, meanAbs: m.meanError, rmse: m.rmse, psnr: m.psnr ?? Infinity,
      percentOver: { 1: 100 * m.fractionOver1, 2: 100 * m.fractionOver2, 8: 100 * m.fractionOver8 },
      worstPixel: m.worstPixel ? { x: m.worstPixel.x, y: m.worstPixel.y } : null,
    };
  }

  showMetrics(m) {
    const fmt = (x, digits = 3) => (Number.isFinite(x) ? x.toFixed(digits) : '∞');
    const rows = [
      ['max-abs', 'max abs error (levels)', String(m.maxAbs) + (m.worstPixel ? ` at (${m.worstPixel.x}, ${m.worstPixel.y})` : '')],
      ['mean-abs', 'mean abs error (levels)', fmt(m.meanAbs)],
      ['rmse', 'RMSE (levels)', fmt(m.rmse)],
      ['psnr', 'PSNR (dB)', fmt(m.psnr, 2)],
      ...kThresholds.map((t) => [`over-${t}`, `pixels off by > ${t}`, `${fmt(m.percentOver[t], 2)} %`]),
    ];
    this.metrics.replaceChildren(
      h('caption', {}, `R, G, B in 8-bit levels over ${m.width}×${m.height} pixels`),
      ...rows.map(([key, label, value]) => h('tr', { dataset: { metric: key } }, h('th', { scope: 'row' }, label), h('td', {}, value))));
    this.metrics.dataset.values = JSON.stringify(m);
  }
}
