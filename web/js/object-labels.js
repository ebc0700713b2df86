// Labels on the image for a material study: when objects of one shape share
// a material except its shininess (the material-study preset's five spheres),
// each gets its shininess under it (the numbers alone, so that neighbours'
// labels do not overlap; one caption says what they are), placed with the
// server's camera math and the object's transform. Read from the scene of the
// image on screen.
import { View } from './camera-math.js';

const kMinStudy = 2;

/** The material an object uses: inline, or by name from scene.materials. */
const materialOf = (scene, object) => (typeof object.material === 'string' ? scene.materials?.[object.material] : object.material) ?? {};

/** [{index, text}] for the objects to label, or [] when the scene is no shininess study. */
export function shininessStudy(scene, defaultShininess) {
  const objects = Array.isArray(scene.objects) ? scene.objects : [];
  const groups = new Map();
  objects.forEach((object, index) => {
    if (!object || typeof object !== 'object') return;
    const { shininess = defaultShininess, ...rest } = materialOf(scene, object);
    const key = `${object.shape}|${JSON.stringify(rest)}`;
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push({ index, shininess });
  });
  const out = [];
  for (const members of groups.values())
    if (members.length >= kMinStudy && new Set(members.map((m) => m.shininess)).size === members.length)
      out.push(...members.map((m) => ({ index: m.index, text: String(m.shininess) })));
  return out.sort((a, b) => a.index - b.index);
}

// glTranslate / glRotate / glScale / glMultMatrix applied to a point, last step first (GL's order).
function applyStep(step, p) {
  const [name] = Object.keys(step);
  const v = step[name];
  if (name === 'translate') return [p[0] + v[0], p[1] + v[1], p[2] + v[2]];
  if (name === 'scale') { const s = typeof v === 'number' ? [v, v, v] : v; return [p[0] * s[0], p[1] * s[1], p[2] * s[2]]; }
  if (name === 'matrix') return [0, 1, 2].map((r) => v[r] * p[0] + v[4 + r] * p[1] + v[8 + r] * p[2] + v[12 + r]);
  if (name === 'rotate') {
    const [deg, ...axis] = v;
    const n = Math.hypot(...axis) || 1;
    const [x, y, z] = axis.map((a) => a / n);
    const c = Math.cos((deg * Math.PI) / 180), s = Math.sin((deg * Math.PI) / 180), t = 1 - c;
    return [(t * x * x + c) * p[0] + (t * x * y - s * z) * p[1] + (t * x * z + s * y) * p[2],
      (t * x * y + s * z) * p[0] + (t * y * y + c) * p[1] + (t * y * z - s * x) * p[2],
      (t * x * z - s * y) * p[0] + (t * y * z + s * x) * p[1] + (t * z * z + c) * p[2]];
  }
  return p;
}

export const objectPoint = (object, p) => (object.transform ?? []).reduceRight((q, step) => applyStep(step, q), p);

/**
 * Places the labels in `root` (a layer over the image, in percent of it).
 * @param model {scene, camera (full), width, height, defaultShininess, radiusOf(object)}
 */
export function drawObjectLabels(root, model) {
  const study = shininessStudy(model.scene, model.defaultShininess);
  if (!study.length) { root.replaceChildren(); root.dataset.labels = '[]'; return []; }
  const view = new View(model.camera, model.width, model.height);
  const placed = study.map(({ index, text }) => {
    const object = model.scene.objects[index];
    const centre = view.toEye(objectPoint(object, [0, 0, 0]));
    // The object's size after its transform, measured along one axis: enough to clear a sphere.
    const rim = view.toEye(objectPoint(object, [model.radiusOf(object), 0, 0]));
    const size = Math.hypot(rim[0] - centre[0], rim[1] - centre[1], rim[2] - centre[2]);
    const at = view.project([centre[0], centre[1] - size * 1.08, centre[2]]);
    return at && { index, text, x: (at[0] / model.width) * 100, y: (at[1] / model.height) * 100 };
  }).filter(Boolean);
  const caption = document.createElement('span');
  caption.className = 'obj-label caption';
  caption.textContent = 'shininess';
  root.replaceChildren(caption, ...placed.map(({ index, text, x, y }) => {
    const label = document.createElement('span');
    label.className = 'obj-label value';
    label.dataset.object = String(index);
    label.textContent = text;
    // Inside the frame: centred on the object, held off the edges.
    label.style.left = `clamp(2.5em, ${x.toFixed(2)}%, calc(100% - 2.5em))`;
    label.style.top = `clamp(0px, ${y.toFixed(2)}%, calc(100% - 1.3em))`;
    return label;
  }));
  root.dataset.labels = JSON.stringify(placed.map(({ index, text }) => ({ index, text })));
  return placed;
}
