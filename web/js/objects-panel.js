// Objects (shape, tessellation, shade model, transform steps, front and back
// material) and the named materials they may refer to.
import { h, section, setSectionOpen, button, uid, numberField, vectorField, colorField, selectField, listField } from './widgets.js';
import { ordered, autoField } from './panels.js';
import { clone, toRgba, fromRgba, grayOf, joinPointer } from './scene.js';
import { plural } from './words.js';

const kMaterialOrder = ['color', 'ambient', 'diffuse', 'specular', 'emission', 'shininess'];
const kSimpleKeys = ['color', 'specular', 'shininess'];  // TW: one colour, one gray, the exponent
const kNewObjectMaterial = { color: 0.8 };               // GL's default diffuse, as TW's one colour
const kMaxOpenObjects = 5;  // more objects than this (the teddy bear's 12) start folded

// Model files (docs/MODELS.md): picked with the button or dropped anywhere on
// the page, uploaded to POST /v1/models (progress in the button), then added
// as an object with the new object's material.
const kModelFiles = '.obj,.ply,.stl,.off,.gltf,.glb';
let addModelFile = null;  // the objects panel on screen's; the page-wide drop handler calls it

function uploadModel(file, progress) {
  return new Promise((resolve, reject) => {
    const xhr = new XMLHttpRequest();
    xhr.open('POST', `/v1/models?filename=${encodeURIComponent(file.name)}`);
    xhr.upload.onprogress = (event) => { if (event.lengthComputable) progress(Math.round((100 * event.loaded) / event.total)); };
    xhr.onload = () => {
      let body = {};
      try { body = JSON.parse(xhr.responseText); } catch { /* not JSON: the status says it */ }
      if (xhr.status === 200 || xhr.status === 201) resolve(body);
      else reject(new Error(body.detail ?? `HTTP ${xhr.status}`));
    };
    xhr.onerror = () => reject(new Error('the upload did not reach the server'));
    xhr.send(file);
  });
}

let dropInstalled = false;
function installModelDrop() {
  if (dropInstalled) return;
  dropInstalled = true;
  document.addEventListener('dragover', (event) => { if (event.dataTransfer?.types?.includes('Files')) event.preventDefault(); });
  document.addEventListener('drop', (event) => {
    const file = event.dataTransfer?.files?.[0];
    if (!file || !addModelFile) return;
    event.preventDefault();
    addModelFile(file);
  });
}

function modelUpload(ctx) {
  const input = h('input', { type: 'file', accept: kModelFiles, hidden: true, 'aria-label': 'model file to upload' });
  const upload = button('Upload model…', () => input.click(), { title: `OBJ, PLY, STL, OFF, glTF 2: or drop the file on the page` });
  addModelFile = async (file) => {
    upload.disabled = true;
    try {
      const info = await uploadModel(file, (percent) => { upload.textContent = `Uploading ${percent}%`; });
      const objects = ctx.get('/objects') ?? [];
      ctx.setQuiet('/objects', [...clone(objects), { shape: 'model', model: info.id, material: clone(kNewObjectMaterial) }]);
      ctx.rebuild();
    } catch (error) {
      upload.disabled = false;
      upload.textContent = 'Upload model…';
      upload.title = `Not uploaded: ${error.message}`;
      ctx.errorSlots?.show?.([{ pointer: '/objects', message: `Model not uploaded: ${error.message}` }]);
    }
  };
  input.onchange = () => { if (input.files?.[0]) addModelFile(input.files[0]); };
  installModelDrop();
  return [upload, input];
}

// A model's id: the stored models (GET /v1/models) to choose from.
function modelField(ctx, pointer) {
  const current = ctx.get(pointer) ?? '';
  const select = h('select', { id: uid(), 'aria-label': pointer }, h('option', { value: current }, current || '(none)'));
  select.onchange = () => ctx.set(pointer, select.value);
  fetch('/v1/models').then((res) => (res.ok ? res.json() : { models: [] })).then(({ models }) => {
    for (const model of models ?? []) {
      if (model.id === current) continue;
      select.append(h('option', { value: model.id }, `${model.id.slice(0, 19)}… · ${model.format}, ${model.triangles} triangles`));
    }
  }).catch(() => {});
  return h('label.field', {}, h('span', {}, 'model (a stored file)'), select);
}

export function objectsSection(ctx, schema, scene) {
  const objects = scene.objects ?? [];
  const shapes = schema.shapes().filter((s) => s !== 'model');  // a model is added by uploading its file
  const shapeSelect = h('select', { id: uid(), 'aria-label': 'shape of the new object' },
    ...shapes.map((s) => h('option', { value: s }, s)));
  const add = button('Add object', () => {
    const object = { shape: shapeSelect.value, material: clone(kNewObjectMaterial) };
    for (const key of schema.requiredShapeKeys(object.shape)) object[key] = exampleFor(key);
    setSectionOpen(`/objects/${objects.length}/geometry`, true);  // a new object: its shape is what is edited next
    ctx.setQuiet('/objects', [...clone(objects), object]);
    ctx.rebuild();
  });
  return section(ctx, { pointer: '/objects', title: `Objects (${objects.length}) and their materials`, actions: [shapeSelect, add, ...modelUpload(ctx)] },
    objects.length === 0 ? h('p.hint', {}, 'Nothing is drawn yet: add an object or load a preset.') : null,
    ...objects.map((object, index) => objectSection(ctx, schema, scene, object, index, objects.length <= kMaxOpenObjects)));
}

// A required array with no default (a mesh's positions): one triangle to start from.
// A model's id: none yet (the scene says unknown_model until one is chosen or uploaded).
function exampleFor(key) {
  if (key === 'model') return '';
  return key === 'positions' ? [0, 0, 0, 1, 0, 0, 0, 1, 0] : [];
}

function objectSection(ctx, schema, scene, object, index, open) {
  const base = `/objects/${index}`;
  const move = (delta) => () => {
    const next = clone(ctx.get('/objects'));
    const [item] = next.splice(index, 1);
    next.splice(index + delta, 0, item);
    ctx.setQuiet('/objects', next);
    ctx.rebuild();
  };
  const count = (ctx.get('/objects') ?? []).length;
  const actions = [
    button('↑', move(-1), { 'aria-label': `Move object ${index} up`, disabled: index === 0 || undefined }),
    button('↓', move(1), { 'aria-label': `Move object ${index} down`, disabled: index === count - 1 || undefined }),
    button('Duplicate', () => {
      const next = clone(ctx.get('/objects'));
      next.splice(index + 1, 0, clone(object));
      ctx.setQuiet('/objects', next);
      ctx.rebuild();
    }, { 'aria-label': `Duplicate object ${index}` }),
    button('Remove', () => {
      const next = clone(ctx.get('/objects'));
      next.splice(index, 1);
      ctx.setQuiet('/objects', next);
      ctx.rebuild();
    }, { 'aria-label': `Remove object ${index}` }),
  ];
  const shapeField = selectField(ctx, { pointer: `${base}/shape`, leaf: { ...schema.objectLeaf(object.shape, 'shape'), kind: 'enum' },
    options: schema.shapes(), onchange: (shape) => { changeShape(ctx, schema, index, shape); ctx.rebuild(); } });
  const parameters = schema.shapeParameters(object.shape).map((leaf) => {
    const pointer = `${base}/${leaf.name}`;
    if (object.shape === 'model' && leaf.name === 'model') return modelField(ctx, pointer);
    if (leaf.kind === 'vector') return vectorField(ctx, { pointer, leaf, names: ['n', 'm'] });
    return autoField(ctx, pointer, leaf);
  });
  const sceneShade = scene.shadeModel ?? schema.sceneLeaf('shadeModel').default;
  const shade = selectField(ctx, { pointer: `${base}/shadeModel`, leaf: schema.objectLeaf(object.shape, 'shadeModel'),
    inherit: `(the scene's: ${sceneShade})`, label: 'shadeModel (this object)' });
  const materialName = typeof object.material === 'string' ? ` · "${object.material}"` : '';
  // The material leads (the lecture's subject); shape, tessellation and transform are folded below it.
  const geometry = section(ctx, { title: 'shape, tessellation, shade model and transform', key: `${base}/geometry`, open: false, className: 'nested.geometry' },
    h('p.hint', {}, schema.shapeDescription(object.shape)),
    shapeField, ...parameters, shade,
    transformSection(ctx, schema, object, base));
  // Which winding is the front: what two-sided lighting's back material follows.
  const frontFace = selectField(ctx, { pointer: `${base}/frontFace`, leaf: schema.objectLeaf(object.shape, 'frontFace'),
    label: 'frontFace', onchange: (value) => { ctx.setQuiet(`${base}/frontFace`, value); ctx.rebuild(); } });
  return section(ctx, { pointer: base, title: `Object ${index} · ${object.shape ?? '?'}${materialName}`, actions, className: 'object', open },
    materialSection(ctx, schema, scene, `${base}/material`, 'material (front)'),
    backMaterialSection(ctx, schema, scene, object, base),
    frontFace,
    geometry);
}

function changeShape(ctx, schema, index, shape) {
  const object = clone(ctx.get(`/objects/${index}`));
  for (const key of Object.keys(object)) if (!schema.objectKeys.includes(key)) delete object[key];
  object.shape = shape;
  for (const key of schema.requiredShapeKeys(shape)) object[key] = exampleFor(key);
  ctx.setQuiet(`/objects/${index}`, object);
}

function transformSection(ctx, schema, object, base) {
  const steps = object.transform ?? [];
  const kinds = schema.transformSteps();
  const kindSelect = h('select', { 'aria-label': 'kind of the new transform step' },
    ...kinds.map((k) => h('option', { value: k.name }, `${k.name} (${k.glName})`)));
  const add = button('Add step', () => {
    const kind = kinds.find((k) => k.name === kindSelect.value);
    ctx.setQuiet(`${base}/transform`, [...clone(steps), { [kind.name]: identityStep(kind) }]);
    ctx.rebuild();
  });
  const leaf = schema.objectLeaf(object.shape, 'transform');
  return section(ctx, { pointer: `${base}/transform`, title: `transform (${plural(steps.length, 'step')}, ${leaf.glName})`,
    open: steps.length > 0, actions: [kindSelect, add], className: 'nested' },
    h('p.hint', {}, leaf.description),
    ...steps.map((step, j) => stepField(ctx, kinds, steps, `${base}/transform`, j)));
}

// The step that changes nothing, to start from.
function identityStep(kind) {
  if (kind.name === 'rotate') return [0, 0, 0, 1];
  if (kind.name === 'scale') return 1;
  if (kind.name === 'matrix') return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  return new Array(kind.length).fill(0);
}

function stepField(ctx, kinds, steps, transformPointer, j) {
  const name = Object.keys(steps[j])[0];
  const kind = kinds.find((k) => k.name === name) ?? { name, glName: '', description: '', length: 3 };
  const pointer = `${transformPointer}/${j}/${name}`;
  const reorder = (delta) => () => {
    const next = clone(steps);
    const [item] = next.splice(j, 1);
    next.splice(j + delta, 0, item);
    ctx.setQuiet(transformPointer, next);
    ctx.rebuild();
  };
  const actions = [
    button('↑', reorder(-1), { 'aria-label': `Move step ${j} up`, disabled: j === 0 || undefined }),
    button('↓', reorder(1), { 'aria-label': `Move step ${j} down`, disabled: j === steps.length - 1 || undefined }),
    button('Remove', () => {
      ctx.setQuiet(transformPointer, steps.filter((_, k) => k !== j));
      ctx.rebuild();
    }, { 'aria-label': `Remove step ${j}` }),
  ];
  const leaf = { name, kind: 'vector', itemKind: 'number', length: kind.length, glName: kind.glName, description: kind.description };
  const value = steps[j][name];
  let field;
  if (name === 'scale' && typeof value === 'number') {
    field = numberField(ctx, { pointer, leaf: { ...leaf, kind: 'number' }, label: 'scale (uniform)' });
    actions.unshift(button('x, y, z', () => { ctx.setQuiet(pointer, [value, value, value]); ctx.rebuild(); },
      { 'aria-label': `Scale step ${j}: separate x, y, z` }));
  } else if (name === 'scale' && kind.uniform) {
    field = vectorField(ctx, { pointer, leaf });
    actions.unshift(button('uniform', () => { ctx.setQuiet(pointer, value[0]); ctx.rebuild(); },
      { 'aria-label': `Scale step ${j}: one number` }));
  } else if (name === 'rotate') {
    field = vectorField(ctx, { pointer, leaf, names: ['angle', 'x', 'y', 'z'], hint: ['angle'] });
  } else if (name === 'matrix') {
    field = listField(ctx, { pointer, leaf: { ...leaf, kind: 'list' }, label: 'matrix (16 numbers, column-major)' });
  } else {
    field = vectorField(ctx, { pointer, leaf });
  }
  return h('div.step', { dataset: { pointer: `${transformPointer}/${j}` } },
    h('div.step-head', {}, h('span.step-title', {}, `step ${j}: ${name}`), ...actions), field);
}

/**
 * A material editor at `pointer`: inline (TW-simple or full GL), a name in
 * /materials, or a classic OpenGL material's name (those /materials does not define).
 */
function materialSection(ctx, schema, scene, pointer, title, { named = true } = {}) {
  const value = ctx.get(pointer);
  const names = Object.keys(scene.materials ?? {});
  const classic = schema.classicMaterials().filter((n) => !names.includes(n));
  const children = [];
  if (named) {
    const id = uid();
    const select = h('select', { id },
      h('option', { value: '' }, '(inline material)'),
      names.length ? h('optgroup', { label: 'Named materials' }, ...names.map((n) => h('option', { value: n }, n))) : null,
      classic.length ? h('optgroup', { label: 'Classic OpenGL materials' }, ...classic.map((n) => h('option', { value: n }, n))) : null);
    select.value = typeof value === 'string' ? value : '';
    select.addEventListener('change', () => {
      if (select.value) ctx.setQuiet(pointer, select.value);
      else ctx.setQuiet(pointer, clone(scene.materials?.[value] ?? schema.classicMaterial(value) ?? {}));  // an inline copy to edit
      ctx.rebuild();
    });
    children.push(h('div.field', {}, h('div.field-head', {}, h('label', { for: id }, 'uses'), h('code.gl', {}, 'glMaterial')), select));
  }
  if (typeof value === 'string' && !names.includes(value) && schema.classicMaterial(value)) {
    const m = schema.classicMaterial(value);
    const rgb = (c) => c.slice(0, 3).join(', ');
    children.push(h('p.hint.classic', {}, `"${value}", the classic OpenGL material: ambient ${rgb(m.ambient)}; `
      + `diffuse ${rgb(m.diffuse)}; specular ${rgb(m.specular)}; shininess ${Math.round(m.shininess * 1000) / 1000}. `
      + 'Choose "(inline material)" to edit a copy.'));
  } else if (typeof value === 'string') {
    children.push(h('p.hint', {}, `Edits go to the named material "${value}" under Named materials.`));
  } else {
    children.push(...materialFields(ctx, schema, pointer, value ?? {}));
  }
  return section(ctx, { pointer, title, className: 'nested material' }, ...children);
}

function materialFields(ctx, schema, pointer, material) {
  const simple = material.color !== undefined;
  const defaults = schema.defaults('material');
  const box = h('input', { type: 'checkbox', id: uid(), checked: simple });
  box.addEventListener('change', () => { setMaterialSimple(ctx, defaults, pointer, box.checked); ctx.rebuild(); });
  const tw = h('div.field-head.check', {}, box,
    h('label', { for: box.id }, 'TW\'s simple controls: one colour for ambient + diffuse, one gray for specular'));
  const keys = ordered(schema.properties('material'), kMaterialOrder)
    .filter((key) => (simple ? kSimpleKeys.includes(key) || material[key] !== undefined && key !== 'ambient' && key !== 'diffuse' : key !== 'color'));
  const fields = keys.map((key) => {
    const leaf = schema.materialLeaf(key);
    const at = `${pointer}/${key}`;
    if (key === 'color') return colorField(ctx, { pointer: at, leaf, fallback: defaults.diffuse });
    if (key === 'specular' && simple)
      return colorField(ctx, { pointer: at, leaf, label: 'specular (gray)', gray: true, fallback: 0 });
    if (leaf.kind === 'color') return colorField(ctx, { pointer: at, leaf, fallback: defaults[key] });
    return autoField(ctx, at, leaf, { fallback: defaults[key] });
  });
  return [tw, ...fields];
}

function setMaterialSimple(ctx, defaults, pointer, simple) {
  const material = clone(ctx.get(pointer) ?? {});
  if (simple) {
    material.color = fromRgba(toRgba(material.diffuse ?? material.ambient ?? defaults.diffuse));
    material.specular = Math.round(grayOf(material.specular, 0) * 1000) / 1000;
    delete material.ambient;
    delete material.diffuse;
  } else {
    const color = material.color;
    delete material.color;
    material.ambient = material.ambient ?? clone(color);
    material.diffuse = material.diffuse ?? clone(color);
    if (typeof material.specular === 'number') material.specular = fromRgba(toRgba(material.specular));
  }
  ctx.setQuiet(pointer, material);
}

function backMaterialSection(ctx, schema, scene, object, base) {
  const pointer = `${base}/backMaterial`;
  const has = object.backMaterial !== undefined;
  const box = h('input', { type: 'checkbox', id: uid(), checked: has });
  box.addEventListener('change', () => {
    if (box.checked) ctx.setQuiet(pointer, clone(typeof object.material === 'object' ? object.material : {}));
    else ctx.remove(pointer);
    ctx.rebuild();
  });
  const leaf = schema.objectLeaf(object.shape, 'backMaterial');
  const toggle = h('div.field-head.check', { title: leaf.description }, box,
    h('label', { for: box.id }, 'separate back material'), h('code.gl', {}, leaf.glName));
  return h('div.back', {}, toggle, has ? materialSection(ctx, schema, scene, pointer, 'backMaterial') : null);
}

export function materialsSection(ctx, schema, scene) {
  const materials = scene.materials ?? {};
  const nameInput = h('input', { type: 'text', id: uid(), placeholder: 'name', 'aria-label': 'name of the new material', size: 10 });
  const add = button('Add material', () => {
    const name = nameInput.value.trim();
    if (!name || name in materials) return;
    ctx.setQuiet(joinPointer(['materials', name]), { color: 0.8 });
    ctx.rebuild();
  });
  const count = Object.keys(materials).length;
  return section(ctx, { pointer: '/materials', title: `Named materials (${count})`, open: count > 0,
    actions: [nameInput, add] },
    ...Object.keys(materials).map((name) => {
      const pointer = joinPointer(['materials', name]);
      const remove = button('Remove', () => { ctx.remove(pointer); ctx.rebuild(); }, { 'aria-label': `Remove material ${name}` });
      const editor = materialSection(ctx, schema, scene, pointer, `"${name}"`, { named: false });
      editor.insertBefore(h('div.section-actions', {}, remove), editor.children[1]);
      return editor;
    }));
}
