// The scene-wide controls: image, camera, light model and lights. Which
// fields exist, their types, GL names, ranges and defaults come from the
// schema; this file only decides the order they appear in (any field the
// schema has and this order does not name is appended, so none is missed).
import { h, section, button, numberField, vectorField, colorField, selectField, checkField, listField } from './widgets.js';
import { lightKind, toRgba, fromRgba, clone } from './scene.js';
import { normalize } from './camera-math.js';

const kOutputOrder = ['width', 'height', 'background', 'samples', 'format'];
const kCameraOrder = ['eye', 'center', 'up', 'projection', 'fovy', 'left', 'right', 'bottom', 'top', 'near', 'far'];
const kOrthoOnly = ['left', 'right', 'bottom', 'top'];
const kLightModelOrder = ['ambient', 'localViewer', 'twoSide', 'colorControl', 'specularTerm'];
const kLightOrder = ['enabled', 'position', 'space', 'color', 'ambient', 'diffuse', 'specular',
  'constantAttenuation', 'linearAttenuation', 'quadraticAttenuation', 'spotDirection', 'spotCutoff', 'spotExponent'];
const kNestedSceneKeys = ['camera', 'lightModel', 'lights', 'materials', 'objects'];
// Light colours may exceed 1 (docs/SCENE.md: GL clamps the lit sum, not each term):
// their sliders travel to 2; the boxes take any number.
const kLightColorSpan = 2;

const isGray = (color) => typeof color === 'number' || (Array.isArray(color) && color[0] === color[1] && color[1] === color[2]);

/** The keys of `properties` in `order`, then any others the schema has. */
export function ordered(properties, order, skip = []) {
  const keys = Object.keys(properties).filter((k) => !skip.includes(k));
  return [...order.filter((k) => keys.includes(k)), ...keys.filter((k) => !order.includes(k))];
}

/** The control a leaf calls for. */
export function autoField(ctx, pointer, leaf, options = {}) {
  const common = { pointer, leaf, ...options };
  switch (leaf.kind) {
    case 'color': return colorField(ctx, common);
    case 'vector': return vectorField(ctx, common);
    case 'boolean': return checkField(ctx, common);
    case 'enum': return selectField(ctx, common);
    case 'list': return listField(ctx, common);
    case 'integer':
    case 'number':
      if (leaf.enum) return selectField(ctx, { ...common, options: leaf.enum });
      return numberField(ctx, common);
    default: return h('p.note', {}, `${leaf.name}: edit in the scene JSON panel`);
  }
}

/** Image size, format, sampling, renderer: everything that is not the lecture's, folded. */
export function outputSection(ctx, schema) {
  const keys = ordered(schema.root.properties, kOutputOrder, [...kNestedSceneKeys, 'shadeModel', 'lighting']);
  return section(ctx, { pointer: '', title: 'Output settings', open: false, className: 'output' },
    h('p.hint', {}, 'Image size, background, sampling, format, detail and renderer.'),
    ...keys.map((key) => autoField(ctx, `/${key}`, schema.sceneLeaf(key))));
}

/** glShadeModel for the whole scene (an object may override it). */
export function shadeModelSection(ctx, schema) {
  return section(ctx, { title: 'Shade model' },
    autoField(ctx, '/shadeModel', schema.sceneLeaf('shadeModel'), { label: 'shadeModel (scene-wide)' }));
}

export function cameraSection(ctx, schema, scene) {
  const properties = schema.properties('camera');
  const ortho = (scene.camera?.projection ?? schema.cameraLeaf('projection').default) === 'ortho';
  const fields = ordered(properties, kCameraOrder).map((key) => {
    if (ortho ? key === 'fovy' : kOrthoOnly.includes(key)) return null;
    const leaf = schema.cameraLeaf(key);
    if (key === 'projection')
      return selectField(ctx, { pointer: '/camera/projection', leaf,
        onchange: (value) => { ctx.setQuiet('/camera/projection', value); ctx.rebuild(); } });
    return autoField(ctx, `/camera/${key}`, leaf, key === 'up' ? { hint: undefined } : {});
  });
  return section(ctx, { pointer: '/camera', title: 'Camera', open: false },
    h('p.hint', {}, 'Drag the image to orbit, use the wheel to zoom (or focus the image: arrow keys, + and −).'),
    ...fields);
}

export function lightModelSection(ctx, schema) {
  const keys = ordered(schema.properties('lightModel'), kLightModelOrder);
  // glEnable(GL_LIGHTING) is the scene's, not the light model's; it leads here,
  // beside what it switches off (the teddy-bear demo's direct colour vs lighting).
  const lighting = checkField(ctx, { pointer: '/lighting', leaf: schema.sceneLeaf('lighting'), label: 'lighting' });
  return section(ctx, { pointer: '/lightModel', title: 'Light model' },
    lighting,
    ...keys.map((key) => {
      const leaf = schema.lightModelLeaf(key);
      // The global ambient is usually a grey: TW's twAmbient(value).
      if (key === 'ambient') return colorField(ctx, { pointer: '/lightModel/ambient', leaf, span: kLightColorSpan, gray: isGray(ctx.get('/lightModel/ambient') ?? leaf.default) });
      return autoField(ctx, `/lightModel/${key}`, leaf);
    }));
}

/** Light i with every field filled in, as the server would (colour shorthand included). */
export function fullLight(schema, light, index) {
  const out = { ...schema.lightDefaults(index), index };
  if (light.color !== undefined) for (const key of ['ambient', 'diffuse', 'specular']) out[key] = light.color;
  return Object.assign(out, light, { index });
}

export function lightsSection(ctx, schema, scene) {
  const max = schema.maxLights();
  const lights = scene.lights;
  const implicit = lights === undefined;
  const list = implicit ? [{}] : lights;
  const add = button('Add light', () => {
    const next = clone(scene.lights ?? [{}]);
    // Lights 1–7 default to black: a new one gets white so that it shows.
    next.push(next.length === 0 ? {} : { position: [2, 2, 2, 1], diffuse: [1, 1, 1], specular: [1, 1, 1] });
    ctx.setQuiet('/lights', next);
    ctx.rebuild();
  }, { disabled: list.length >= max || undefined });
  const none = button('No lights', () => { ctx.setQuiet('/lights', []); ctx.rebuild(); },
    { disabled: Array.isArray(lights) && lights.length === 0 ? true : undefined });
  const reset = button('Default light', () => { ctx.remove('/lights'); ctx.rebuild(); },
    { disabled: implicit ? true : undefined });
  const leaf = schema.sceneLeaf('lights');
  return section(ctx, { pointer: '/lights', title: `Lights (${list.length} of at most ${max}, ${leaf.glName})`, actions: [add, none, reset] },
    implicit ? h('p.hint', {}, 'No "lights" array: one light with GL_LIGHT0\'s defaults. Editing it writes "lights".') : null,
    list.length === 0 ? h('p.hint', {}, '"lights": [] — no lights: only emission and the global ambient light.') : null,
    ...list.map((light, index) => lightSection(ctx, schema, light, index)));
}

function lightSection(ctx, schema, light, index) {
  const base = `/lights/${index}`;
  const defaults = schema.lightDefaults(index);
  const kind = lightKind(light, defaults);
  const simple = light.color !== undefined;
  const leafOf = (key) => schema.lightLeaf(index, key);
  const remove = button('Remove', () => {
    const next = clone(ctx.get('/lights') ?? [{}]);
    next.splice(index, 1);
    ctx.setQuiet('/lights', next);
    ctx.rebuild();
  }, { 'aria-label': `Remove GL_LIGHT${index}` });
  const kindSelect = selectField(ctx, {
    pointer: `${base}/kind`, label: 'type', options: ['directional', 'point', 'spot'],
    leaf: { name: 'type', kind: 'enum', glName: 'GL_POSITION w, GL_SPOT_CUTOFF', description: 'directional: w = 0; point: w ≠ 0, cutoff 180; spot: w ≠ 0, cutoff ≤ 90' },
    fallback: kind,
    onchange: (value) => { setLightKind(ctx, schema, index, value); ctx.rebuild(); },
  });
  const twBox = h('input', { type: 'checkbox', id: `light${index}-tw`, checked: simple,
    onchange: () => { setLightSimple(ctx, schema, index, twBox.checked); ctx.rebuild(); } });
  const tw = h('div.field-head.check', {}, twBox,
    h('label', { for: twBox.id }, 'one colour for ambient, diffuse and specular (TW\'s twLight)'));
  const fields = ordered(schema.properties(index === 0 ? 'light0' : 'light'), kLightOrder).map((key) => {
    if (simple ? ['ambient', 'diffuse', 'specular'].includes(key) : key === 'color') return null;
    if (kind === 'directional' && key.endsWith('Attenuation')) return null;
    if (kind !== 'spot' && key.startsWith('spot')) return null;
    const leaf = leafOf(key);
    const pointer = `${base}/${key}`;
    if (key === 'position') return vectorField(ctx, { pointer, leaf, fallback: defaults.position });
    if (key === 'color') return colorField(ctx, { pointer, leaf, fallback: defaults.diffuse, span: kLightColorSpan });
    if (leaf.kind === 'color') return colorField(ctx, { pointer, leaf, fallback: defaults[key], span: kLightColorSpan });
    return autoField(ctx, pointer, leaf, { fallback: defaults[key] });
  });
  return section(ctx, { pointer: base, title: `GL_LIGHT${index} · ${kind}`, actions: [remove], className: 'light' },
    kindSelect, tw, ...fields);
}

function setLightKind(ctx, schema, index, kind) {
  const defaults = schema.lightDefaults(index);
  const base = `/lights/${index}`;
  const position = [...(ctx.get(`${base}/position`) ?? defaults.position)];
  if (kind === 'directional') {
    position[3] = 0;
    ctx.remove(`${base}/spotCutoff`);
  } else {
    if (position[3] === 0) position[3] = 1;
    if (kind === 'point') ctx.remove(`${base}/spotCutoff`);
    else {
      const cutoff = schema.lightLeaf(index, 'spotCutoff');
      if ((ctx.get(`${base}/spotCutoff`) ?? 180) === 180) ctx.setQuiet(`${base}/spotCutoff`, cutoff.max / 2);
      // Aim a new spotlight from where it is at the scene's origin.
      if (ctx.get(`${base}/spotDirection`) === undefined)
        ctx.setQuiet(`${base}/spotDirection`, normalize(position.slice(0, 3).map((x) => -x)).map((x) => Math.round(x * 1000) / 1000));
    }
  }
  ctx.setQuiet(`${base}/position`, position);
}

function setLightSimple(ctx, schema, index, simple) {
  const base = `/lights/${index}`;
  const defaults = schema.lightDefaults(index);
  if (simple) {
    const diffuse = ctx.get(`${base}/diffuse`) ?? defaults.diffuse;
    for (const key of ['ambient', 'diffuse', 'specular']) ctx.remove(`${base}/${key}`);
    ctx.setQuiet(`${base}/color`, fromRgba(toRgba(diffuse)));
  } else {
    const color = ctx.get(`${base}/color`);
    ctx.remove(`${base}/color`);
    for (const key of ['ambient', 'diffuse', 'specular']) ctx.setQuiet(`${base}/${key}`, clone(color));
  }
}
