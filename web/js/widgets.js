// Form controls bound to JSON Pointers in the scene. Every control is
// labelled, shows its GL name and legal range (from the schema leaf), and owns
// an error slot where the server's problem for that pointer is shown.
import { rangeText } from './schema.js';
import { toRgba, fromRgba, tidy } from './scene.js';

let nextId = 0;
export const uid = (prefix = 'f') => `${prefix}${++nextId}`;

/** Builds an element: h('div.cls', {attr: v, onclick: f}, ...children). */
export function h(tag, attrs = {}, ...children) {
  const [name, ...classes] = tag.split('.');
  const element = document.createElement(name);
  if (classes.length) element.className = classes.join(' ');
  for (const [key, value] of Object.entries(attrs ?? {})) {
    if (value === undefined || value === null || value === false) continue;
    if (key.startsWith('on')) element.addEventListener(key.slice(2), value);
    else if (key === 'dataset') Object.assign(element.dataset, value);
    else if (key in element && typeof value !== 'string') element[key] = value;
    else element.setAttribute(key, value === true ? '' : value);
  }
  for (const child of children.flat()) {
    if (child === undefined || child === null || child === false) continue;
    element.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return element;
}

// Slider travel where the schema gives no bound: the number field beside the
// slider takes any value; these only say how far the slider itself moves.
const kSoftSpan = 10;        // positions, directions, ortho extents, attenuation factors
const kColorTravel = [0, 1]; // colour components (GL clamps the final colour to [0, 1])
const kMaxColorBoundsSpan = 4;  // schema bounds wider than this are guards, not a slider's travel

function travel(leaf, value, hint, colorSpan = kColorTravel[1]) {
  let lo = leaf.min, hi = leaf.max;
  const step = leaf.kind === 'integer' || leaf.itemKind === 'integer' ? 1 : undefined;
  if (hint === 'color') { lo ??= kColorTravel[0]; hi ??= colorSpan; }
  const span = Math.max(kSoftSpan, 2 * Math.abs(Number(value) || 0));
  if (hint === 'angle') { lo ??= -180; hi ??= 180; }
  lo ??= hi !== undefined ? Math.min(hi - span, 0) : -span;
  hi ??= lo >= 0 ? lo + span : span;
  const width = hi - lo;
  const resolution = step ?? (width <= 2 ? 0.001 : width <= 20 ? 0.01 : 0.1);
  if (leaf.minExclusive) lo += resolution;
  if (leaf.maxExclusive) hi -= resolution;
  if (typeof value === 'number') { lo = Math.min(lo, value); hi = Math.max(hi, value); }
  return { lo, hi, step: resolution };
}

/** The context every control works through: the app supplies it. */
export class FormContext {
  constructor({ get, set, remove, rebuild, errorSlots }) {
    Object.assign(this, { get, set, remove, rebuild, errorSlots });
    this.refreshers = [];
  }
  refreshAll() { for (const refresh of this.refreshers) refresh(); }
  reset() { this.refreshers = []; this.errorSlots.clear(); }
}

function head(leaf, id, label, extra = {}) {
  const gl = extra.glName ?? leaf?.glName;
  return h('div.field-head', { title: leaf?.description || undefined },
    h('label', { for: id }, label ?? leaf?.name),
    gl ? h('code.gl', {}, gl) : null,
    extra.showRange === false || !leaf ? null : h('span.range', { id: `${id}-range` }, rangeText(leaf)));
}

/** A field row with its error slot, registered under `pointer`. */
function fieldRow(ctx, pointer, id, children, focusTarget) {
  const error = h('p.field-error', { id: `${id}-error`, role: 'alert', hidden: true });
  const row = h('div.field', { dataset: { pointer } }, ...children, error);
  ctx.errorSlots.register(pointer, { row, error, focus: () => focusTarget()?.focus() });
  return row;
}

/** A slider with its numeric field. get() reads the value, write(v) stores it. */
function sliderPair({ id, leaf, label, value, write, hint, rangeHidden, span }) {
  const t = travel(leaf, value, hint, span);
  const number = h('input.num', { type: 'number', id, step: String(t.step), value: String(value),
    'aria-describedby': rangeHidden ? undefined : `${id}-range ${id}-error` });
  if (leaf.min !== undefined && !leaf.alsoAllowed?.length && !leaf.minExclusive) number.min = String(leaf.min);
  if (leaf.max !== undefined && !leaf.alsoAllowed?.length && !leaf.maxExclusive) number.max = String(leaf.max);
  const slider = h('input.slider', { type: 'range', min: String(t.lo), max: String(t.hi), step: String(t.step),
    value: String(value), 'aria-label': `${label} (slider)`, tabIndex: 0 });
  slider.addEventListener('input', () => {
    const v = Number(slider.value);
    number.value = String(v);
    write(v);
  });
  number.addEventListener('input', () => {
    if (number.value === '' || !Number.isFinite(number.valueAsNumber)) return;
    const v = number.valueAsNumber;
    if (v < Number(slider.min)) slider.min = String(v);
    if (v > Number(slider.max)) slider.max = String(v);
    slider.value = String(v);
    write(v);
  });
  const set = (v) => {
    if (document.activeElement === number) return;
    number.value = String(v);
    if (v < Number(slider.min)) slider.min = String(v);
    if (v > Number(slider.max)) slider.max = String(v);
    slider.value = String(v);
  };
  return { element: h('div.pair', {}, slider, number), number, slider, set };
}

/** A number: a slider and a numeric field. */
export function numberField(ctx, { pointer, leaf, label, fallback, hint, extra }) {
  const id = uid();
  const current = () => ctx.get(pointer) ?? fallback ?? leaf.default ?? leaf.min ?? 0;
  const pair = sliderPair({ id, leaf, label: label ?? leaf.name, value: current(), hint,
    write: (v) => ctx.set(pointer, v) });
  ctx.refreshers.push(() => pair.set(current()));
  return fieldRow(ctx, pointer, id, [head(leaf, id, label), pair.element, extra], () => pair.number);
}

/** A fixed-length vector, one slider and numeric field per component. */
export function vectorField(ctx, { pointer, leaf, label, names, fallback, hint }) {
  const id = uid();
  const current = () => ctx.get(pointer) ?? fallback ?? leaf.default ?? new Array(leaf.length).fill(0);
  const pairs = [];
  const components = (names ?? ['x', 'y', 'z', 'w']).slice(0, leaf.length).map((name, i) => {
    const componentLeaf = { ...leaf, kind: leaf.itemKind ?? 'number' };
    const pair = sliderPair({ id: i === 0 ? id : uid(), leaf: componentLeaf, label: `${label ?? leaf.name} ${name}`,
      value: current()[i], hint: Array.isArray(hint) ? hint[i] : hint, rangeHidden: i !== 0,
      write: (v) => { const vector = [...current()]; vector[i] = v; ctx.set(pointer, vector); } });
    pairs.push(pair);
    const componentLabel = h('label.component', { for: pair.number.id }, name);
    return h('div.component-row', {}, componentLabel, pair.element);
  });
  ctx.refreshers.push(() => current().forEach((v, i) => pairs[i]?.set(v)));
  return fieldRow(ctx, pointer, id, [head(leaf, id, label), ...components], () => pairs[0].number);
}

const hex = (x) => Math.round(Math.min(1, Math.max(0, x)) * 255).toString(16).padStart(2, '0');
const kChannels = ['r', 'g', 'b', 'a'];
// Which colours the user switched to one grey slider (or back), by pointer:
// kept across rebuilds of the controls.
const grayModes = new Map();

/**
 * A colour: a swatch (clamped to what a screen shows), and either a slider and
 * a number box per channel (r, g, b, a) or one grey slider for r = g = b (TW's
 * twAmbient(value), a grey specular), switched by a button. A grey with alpha 1
 * is written as the contract's one-number shorthand.
 * `span` is how far the colour sliders travel when the schema sets no bound
 * (light colours may exceed 1); the boxes take any value.
 */
export function colorField(ctx, { pointer, leaf, label, fallback, gray, span = 1 }) {
  const id = uid();
  const name = label ?? leaf.name;
  const current = () => toRgba(ctx.get(pointer), fallback ?? leaf.default);
  const isGray = () => grayModes.get(pointer) ?? (gray || typeof ctx.get(pointer) === 'number');
  const swatch = h('input.swatch', { type: 'color', 'aria-label': `${name} (colour picker)` });
  const body = h('div.channels', {});
  const mode = button('one grey slider', () => {
    const toGray = !isGray();
    grayModes.set(pointer, toGray);
    if (toGray) {
      const rgba = current();
      const g = tidy((rgba[0] + rgba[1] + rgba[2]) / 3);
      if (rgba.slice(0, 3).some((c) => c !== g)) write([g, g, g, rgba[3]], true);
    }
    render();
  }, { 'aria-label': `${name}: one grey slider for r, g and b`, class: 'gray-toggle' });
  let pairs = [];
  const write = (rgba, asGray) => {
    ctx.set(pointer, asGray && rgba[3] === 1 ? rgba[0] : fromRgba(rgba));
    show();
  };
  // The contract's channel bounds bound the sliders when they make a usable travel;
  // guard bounds far apart (a ±1e30 overflow guard) leave the soft span.
  const bounded = leaf.min !== undefined && leaf.max !== undefined && leaf.max - leaf.min <= kMaxColorBoundsSpan;
  const channelLeaf = (i) => ({ ...leaf, kind: 'number', ...(bounded ? {} : { min: undefined, max: undefined }),
    ...(i === 3 ? { min: bounded ? leaf.min : 0, max: bounded ? leaf.max : 1 } : {}) });
  const row = (text, pair) => h('div.component-row', {}, h('label.component', { for: pair.number.id }, text), pair.element);
  function render() {
    const rgba = current();
    const grayNow = isGray();
    mode.setAttribute('aria-pressed', String(grayNow));
    if (grayNow) {
      const pair = sliderPair({ id, leaf: channelLeaf(0), label: `${name} grey`, value: tidy((rgba[0] + rgba[1] + rgba[2]) / 3),
        hint: 'color', span, write: (v) => { const next = current(); write([v, v, v, next[3]], true); } });
      pairs = [{ pair, of: (c) => tidy((c[0] + c[1] + c[2]) / 3) }];
      body.replaceChildren(row('grey', pair));
    } else {
      pairs = kChannels.map((channel, i) => ({ of: (c) => tidy(c[i]), pair: sliderPair({ id: i === 0 ? id : uid(), leaf: channelLeaf(i),
        label: `${name} ${channel}`, value: tidy(rgba[i]), hint: 'color', span: i === 3 ? 1 : span, rangeHidden: i !== 0,
        write: (v) => { const next = current(); next[i] = v; write(next, false); } }) }));
      body.replaceChildren(...pairs.map(({ pair }, i) => row(kChannels[i], pair)));
    }
    show();
  }
  function show() {
    const rgba = current();
    swatch.value = `#${hex(rgba[0])}${hex(rgba[1])}${hex(rgba[2])}`;
    for (const { pair, of } of pairs) pair.set(of(rgba));
  }
  swatch.addEventListener('input', () => {
    const v = swatch.value, rgba = current();
    for (let i = 0; i < 3; i++) rgba[i] = tidy(parseInt(v.slice(1 + 2 * i, 3 + 2 * i), 16) / 255);
    if (isGray() && (rgba[0] !== rgba[1] || rgba[1] !== rgba[2])) { grayModes.set(pointer, false); write(rgba, false); render(); return; }
    write(rgba, isGray());
  });
  render();
  ctx.refreshers.push(show);
  return fieldRow(ctx, pointer, id, [head(leaf, id, label), h('div.color', {}, swatch, mode), body],
    () => pairs[0]?.pair.number);
}

/** A string enum (or a numeric one such as samples) as a select. */
export function selectField(ctx, { pointer, leaf, label, options, fallback, inherit, onchange }) {
  const id = uid();
  const values = options ?? leaf.enum;
  const select = h('select', { id, 'aria-describedby': `${id}-error` },
    inherit ? h('option', { value: '' }, inherit) : null,
    ...values.map((v) => h('option', { value: String(v) }, String(v))));
  const current = () => ctx.get(pointer) ?? (inherit ? '' : fallback ?? leaf.default);
  select.value = String(current());
  select.addEventListener('change', () => {
    const raw = select.value;
    if (onchange) return onchange(raw);
    if (raw === '' && inherit) ctx.remove(pointer);
    else ctx.set(pointer, typeof values[0] === 'number' ? Number(raw) : raw);
  });
  ctx.refreshers.push(() => { if (document.activeElement !== select) select.value = String(current()); });
  return fieldRow(ctx, pointer, id, [head(leaf, id, label, { showRange: false }), select], () => select);
}

export function checkField(ctx, { pointer, leaf, label, fallback }) {
  const id = uid();
  const current = () => ctx.get(pointer) ?? fallback ?? leaf.default ?? false;
  const box = h('input', { type: 'checkbox', id, checked: Boolean(current()), 'aria-describedby': `${id}-error` });
  box.addEventListener('change', () => ctx.set(pointer, box.checked));
  ctx.refreshers.push(() => { box.checked = Boolean(current()); });
  return fieldRow(ctx, pointer, id, [h('div.field-head.check', { title: leaf.description || undefined },
    box, h('label', { for: id }, label ?? leaf.name), leaf.glName ? h('code.gl', {}, leaf.glName) : null)], () => box);
}

/** A list of numbers (mesh positions, normals, indices) as text. */
export function listField(ctx, { pointer, leaf, label }) {
  const id = uid();
  const area = h('textarea.list', { id, rows: 2, spellcheck: false, 'aria-describedby': `${id}-range ${id}-error` });
  const current = () => ctx.get(pointer);
  const show = () => { if (document.activeElement !== area) area.value = (current() ?? []).join(', '); };
  area.addEventListener('input', () => {
    const text = area.value.trim();
    if (text === '') return ctx.remove(pointer);
    const numbers = text.split(/[\s,]+/).filter(Boolean).map(Number);
    if (numbers.every(Number.isFinite)) ctx.set(pointer, numbers);
  });
  show();
  ctx.refreshers.push(show);
  return fieldRow(ctx, pointer, id, [head(leaf, id, label), area], () => area);
}

// Sections the user opened or closed, by pointer (or title): a rebuild of the
// controls (adding a light, switching a shape) keeps them as they were.
const openSections = new Map();

/** A group box that errors at or below `pointer` fall back to. */
export function section(ctx, { pointer, title, open = true, actions = [], className = '', key }, ...children) {
  const error = h('p.field-error', { role: 'alert', hidden: true });
  const summary = h('summary', {}, h('span.section-title', {}, title));
  const toolbar = actions.length ? h('div.section-actions', {}, ...actions) : null;
  const remembered = key ?? pointer ?? title;
  const details = h(`details.section${className ? '.' + className : ''}`,
    { open: openSections.get(remembered) ?? open, dataset: pointer !== undefined ? { pointer } : undefined },
    summary, toolbar, error, ...children);
  details.addEventListener('toggle', () => openSections.set(remembered, details.open));
  if (pointer !== undefined) ctx.errorSlots.register(pointer, { row: details, error, focus: () => summary.focus() });
  return details;
}

/** Opens (or closes) a section the next time the controls are built. */
export function setSectionOpen(key, open) { openSections.set(key, open); }

/** Forgets what was opened under lights and objects: a new scene starts as built. */
export function forgetListSections() {
  for (const key of [...openSections.keys()]) if (/^\/(lights|objects)\//.test(key)) openSections.delete(key);
}

export function button(label, onclick, attrs = {}) {
  return h('button', { type: 'button', onclick, ...attrs }, label);
}
