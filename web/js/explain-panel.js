// "Explain a pixel" (issue 15): a click on the image asks POST /v1/explain
// for that pixel and shows every term of the lighting equation beside the
// image (a swatch of its colour, the GL names of what produced it), the sum
// and the GL image's value; N, L, V and H are drawn at the point on a canvas
// over the image. The term toggles set the scene's "terms" (all on: absent).
import { h } from './widgets.js';
import { View, add, scale, normalize } from './camera-math.js';

export const kTerms = ['emission', 'globalAmbient', 'ambient', 'diffuse', 'specular'];
const kVectorColors = { N: '#ffffff', L: '#ffd34d', V: '#4dd2ff', H: '#ff6b6b' };
const kArrowPixels = 40;  // on-screen length of each vector

const fmt = (v) => (Array.isArray(v) ? `(${v.map((x) => Number(x).toFixed(3)).join(', ')})` : v === null || v === undefined ? '–' : Number(v).toFixed(4));
const swatchColor = (rgb) => `rgb(${rgb.slice(0, 3).map((c) => Math.round(Math.min(1, Math.max(0, c)) * 255)).join(',')})`;
// The colour through the CSSOM: the page's CSP allows no inline style attribute.
const swatch = (rgb) => {
  const element = h('span.swatch', { title: fmt(rgb) });
  element.style.backgroundColor = swatchColor(rgb);
  return element;
};

function termRow(name, term) {
  return h('tr', { dataset: { term: name } },
    h('th', { scope: 'row' }, name), h('td', {}, swatch(term.rgb), ` ${fmt(term.rgb)}`), h('td.gl', {}, h('code', {}, term.gl)));
}

export class ExplainPanel {
  /**
   * @param root the panel's element
   * @param {{scene: () => object, camera: (scene) => object, size: (scene) => {width, height},
   *          terms: () => string[]|undefined, setTerms: (terms: string[]|undefined) => void}} host
   */
  constructor(root, host) {
    this.root = root;
    this.host = host;
    this.answer = null;
    this.toggles = h('fieldset.terms', {}, h('legend', {}, 'Draw only these terms'),
      ...kTerms.map((term) => h('label.check', {}, h('input', { type: 'checkbox', dataset: { term }, checked: true,
        onchange: () => this.termsChanged() }), ` ${term}`)));
    this.output = h('div.explain-output', { 'aria-live': 'polite' },
      h('p.hint', {}, 'Click on the image to see every term of the lighting equation at that pixel.'));
    root.replaceChildren(this.toggles, this.output);
  }

  /** The toggles as the scene says (after a preset or an edit). */
  syncTerms() {
    const terms = this.host.terms();
    for (const box of this.toggles.querySelectorAll('input')) box.checked = !terms || terms.includes(box.dataset.term);
  }

  termsChanged() {
    const chosen = [...this.toggles.querySelectorAll('input')].filter((box) => box.checked).map((box) => box.dataset.term);
    if (chosen.length === 0) {  // at least one term: put the last one back
      this.syncTerms();
      return;
    }
    const lightTerms = (this.host.terms() ?? []).filter((t) => t.startsWith('light:'));
    this.host.setTerms(chosen.length === kTerms.length && lightTerms.length === 0 ? undefined : [...chosen, ...lightTerms]);
  }

  /** Explains pixel (x, y) of the scene on screen. */
  async explainAt(x, y) {
    const scene = this.host.scene();
    this.output.replaceChildren(h('p.hint', {}, `Explaining pixel (${x}, ${y})…`));
    const response = await fetch('/v1/explain', { method: 'POST', headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ scene, x, y }) });
    const answer = await response.json().catch(() => ({}));
    if (!response.ok) {
      this.answer = null;
      this.output.replaceChildren(h('p.error', {}, answer.detail ?? `HTTP ${response.status}`));
      return null;
    }
    this.answer = { ...answer, scene };
    this.show(answer);
    return answer;
  }

  show(a) {
    const head = h('p.explain-head', { dataset: { hit: String(a.hit) } }, `Pixel (${a.x}, ${a.y}): `);
    if (!a.hit) {
      head.append(`nothing hit — the background `, swatch(a.background), ` ${fmt(a.background)}`);
      this.output.replaceChildren(head, a.image ? h('p', {}, `GL image: ${a.image.rgba8.join(', ')}`) : '');
      return;
    }
    head.append(`object ${a.object} (${a.shape}), ${a.face} face, ${a.shadeModel}`);
    const rows = [termRow('emission', a.emission), termRow('global ambient', a.globalAmbient)];
    for (const light of a.lights) {
      const facts = [`L ${fmt(light.L)}`, light.distance !== null ? `d ${fmt(light.distance)}, att ${fmt(light.attenuation)}` : null,
        light.spot ? `spot ${fmt(light.spot.angleDeg)}° of ${light.spot.cutoffDeg}°${light.spot.excluded ? ' (excluded)' : ''}, factor ${fmt(light.spot.factor)}` : null,
        `n·L ${fmt(light.nDotL)}`, `gate ${light.gate ? 'open' : 'shut'}`,
        light.nDotH !== undefined && light.nDotH !== null ? `n·h ${fmt(light.nDotH)}` : null,
        light.rDotV !== undefined && light.rDotV !== null ? `r·v ${fmt(light.rDotV)}` : null].filter(Boolean).join(', ');
      rows.push(h('tr.light', {}, h('th', { scope: 'row', colspan: 3 }, `${light.gl} (${light.type}): ${facts}`)));
      for (const part of ['ambient', 'diffuse', 'specular']) rows.push(termRow(`  ${part}`, light[part]));
    }
    const table = h('table.explain', {}, h('thead', {}, h('tr', {}, h('th', {}, 'term'), h('th', {}, 'RGB'), h('th', {}, 'GL'))), h('tbody', {}, ...rows));
    const sum = h('p.explain-sum', {}, 'c_pri before clamping ', swatch(a.sum.primary), ` ${fmt(a.sum.primary)}; colour `,
      swatch(a.sum.color), ` ${fmt(a.sum.color)} (${a.sum.rule})`);
    const image = a.image ? h('p.explain-image', {}, `GL image rgba8 ${a.image.rgba8.join(', ')}; reference ${a.reference.rgba8.join(', ')}`,
      a.gl ? `; predicted from the triangle's vertices ${a.gl.predictedRgba8.join(', ')}` : '') : '';
    const why = a.difference ? h('ul.explain-why', {}, ...a.difference.explanation.map((text) => h('li', {}, text))) : '';
    this.output.replaceChildren(head, table, sum, image, why);
  }

  /** N, L, V and H at the explained point, projected onto a canvas over the image. */
  drawVectors(canvas, displayed) {
    const ratio = window.devicePixelRatio || 1;
    canvas.width = Math.round(displayed.width * ratio);
    canvas.height = Math.round(displayed.height * ratio);
    const g = canvas.getContext('2d');
    g.clearRect(0, 0, canvas.width, canvas.height);
    const drawn = [];
    const a = this.answer;
    canvas.hidden = !a?.hit;
    if (!a?.hit) { canvas.dataset.drawn = '[]'; return drawn; }
    const { width, height } = this.host.size(a.scene);
    const view = new View(this.host.camera(a.scene), width, height);
    const toCanvas = (p) => [(p[0] / width) * canvas.width, (p[1] / height) * canvas.height];
    const origin = view.project(a.point.eye);
    if (!origin) return drawn;
    const from = toCanvas(origin);
    const vectors = [['N', a.normal], ['V', a.viewer]];
    for (const light of a.lights) {
      vectors.push([`L${light.light}`, light.L]);
      if (light.halfVector) vectors.push([`H${light.light}`, light.halfVector]);
    }
    g.lineWidth = 2 * ratio;
    g.font = `${12 * ratio}px system-ui, sans-serif`;
    const depth = Math.abs(a.point.eye[2]) || 1;
    for (const [name, v] of vectors) {
      const tip = view.project(add(a.point.eye, scale(normalize(v), depth * 0.15)));
      if (!tip) continue;
      const to = toCanvas(tip);
      const dx = to[0] - from[0], dy = to[1] - from[1];
      const len = Math.hypot(dx, dy) || 1;
      // A fixed on-screen length along the projected direction (a vector towards the viewer projects short).
      const k = len > 1e-3 ? (kArrowPixels * ratio) / len : 0;
      const end = [from[0] + dx * k, from[1] + dy * k];
      g.strokeStyle = g.fillStyle = kVectorColors[name[0]];
      g.beginPath();
      g.moveTo(from[0], from[1]);
      g.lineTo(end[0], end[1]);
      g.stroke();
      g.fillText(name, end[0] + 3 * ratio, end[1]);
      drawn.push({ name, from: from.map((c) => c / ratio), to: end.map((c) => c / ratio) });
    }
    canvas.dataset.drawn = JSON.stringify(drawn);
    return drawn;
  }
}
