// "Show lights": a marker at each light's position and each spotlight's cone,
// drawn on a canvas over the image with the server's own camera math
// (camera-math.js), as the teddy-bear demo's option drew them in GL.
import { View, add, scale, normalize, cross, length, sub } from './camera-math.js';
import { lightKind } from './scene.js';

const kConeSegments = 32;
const kMaxDrawnCutoffDeg = 80;  // a 90° cone is a plane: draw it as a wide cone
const kColors = ['#ffd34d', '#4dd2ff', '#ff6b6b', '#7dff7a', '#d59bff', '#ff9f43', '#ffffff', '#9aa7ff'];

/**
 * @param canvas the overlay canvas (its pixel size is set here)
 * @param displayed {width, height} of the image on screen (CSS pixels)
 * @param model {camera (full), width, height, lights: [{...full light, index}]}
 */
export function drawLights(canvas, displayed, model) {
  const ratio = window.devicePixelRatio || 1;
  canvas.width = Math.round(displayed.width * ratio);
  canvas.height = Math.round(displayed.height * ratio);
  const g = canvas.getContext('2d');
  g.clearRect(0, 0, canvas.width, canvas.height);
  const view = new View(model.camera, model.width, model.height);
  const toCanvas = (p) => (p ? [(p[0] / model.width) * canvas.width, (p[1] / model.height) * canvas.height] : null);
  const project = (eyePoint) => toCanvas(view.project(eyePoint));
  const centerEye = view.toEye(model.camera.center);
  const drawn = [];
  g.lineWidth = 1.5 * ratio;
  g.font = `${12 * ratio}px system-ui, sans-serif`;
  for (const light of model.lights) {
    if (!light.enabled) continue;
    const color = kColors[light.index % kColors.length];
    g.strokeStyle = g.fillStyle = color;
    const kind = lightKind(light, light);
    const position = light.space === 'eye' ? light.position : null;
    if (kind === 'directional') {
      const direction = normalize(light.space === 'eye' ? light.position.slice(0, 3) : view.directionToEye(light.position));
      const reach = Math.max(1, length(centerEye)) * 0.5;
      const from = project(add(centerEye, scale(direction, reach)));
      const to = project(centerEye);
      if (from && to) arrow(g, from, to, ratio, `L${light.index} directional`);
      drawn.push({ index: light.index, kind, at: from });
      continue;
    }
    const w = light.position[3];
    const point = position ? scale(position.slice(0, 3), 1 / w) : view.toEye(scale(light.position.slice(0, 3), 1 / w));
    const at = project(point);
    if (at) marker(g, at, ratio, `L${light.index} ${kind}`);
    if (kind === 'spot') cone(g, view, project, point, light, centerEye, ratio);
    drawn.push({ index: light.index, kind, at });
  }
  canvas.dataset.drawn = JSON.stringify(drawn.map((d) => ({ ...d, at: d.at?.map((x) => Math.round(x / ratio)) })));
  return drawn;
}

function marker(g, [x, y], ratio, label) {
  g.beginPath();
  g.arc(x, y, 6 * ratio, 0, 2 * Math.PI);
  g.stroke();
  g.beginPath();
  g.arc(x, y, 2 * ratio, 0, 2 * Math.PI);
  g.fill();
  g.fillText(label, x + 9 * ratio, y - 6 * ratio);
}

function arrow(g, from, to, ratio, label) {
  g.beginPath();
  g.moveTo(...from);
  g.lineTo(...to);
  g.stroke();
  const angle = Math.atan2(to[1] - from[1], to[0] - from[0]);
  const size = 9 * ratio;
  g.beginPath();
  g.moveTo(...to);
  g.lineTo(to[0] - size * Math.cos(angle - 0.4), to[1] - size * Math.sin(angle - 0.4));
  g.lineTo(to[0] - size * Math.cos(angle + 0.4), to[1] - size * Math.sin(angle + 0.4));
  g.closePath();
  g.fill();
  g.fillText(label, from[0] + 6 * ratio, from[1] - 6 * ratio);
}

// The cone drawn from the apex to the plane through the centre of interest.
function cone(g, view, project, apex, light, centerEye, ratio) {
  const axis = normalize(light.space === 'eye' ? light.spotDirection : view.directionToEye(light.spotDirection));
  if (length(axis) === 0) return;
  const reach = Math.max(0.5, length(sub(centerEye, apex)));
  const cutoff = (Math.min(light.spotCutoff, kMaxDrawnCutoffDeg) * Math.PI) / 180;
  const radius = reach * Math.tan(cutoff);
  const helper = Math.abs(axis[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const u = normalize(cross(axis, helper)), v = cross(axis, u);
  const base = add(apex, scale(axis, reach));
  const rim = [];
  for (let i = 0; i <= kConeSegments; i++) {
    const t = (i / kConeSegments) * 2 * Math.PI;
    rim.push(project(add(base, add(scale(u, radius * Math.cos(t)), scale(v, radius * Math.sin(t))))));
  }
  const top = project(apex);
  g.save();
  g.setLineDash([4 * ratio, 3 * ratio]);
  g.beginPath();
  rim.forEach((p, i) => { if (!p) return; if (i === 0 || !rim[i - 1]) g.moveTo(...p); else g.lineTo(...p); });
  g.stroke();
  if (top) for (let i = 0; i < kConeSegments; i += kConeSegments / 4) {
    if (!rim[i]) continue;
    g.beginPath();
    g.moveTo(...top);
    g.lineTo(...rim[i]);
    g.stroke();
  }
  const axisEnd = project(base);
  if (top && axisEnd) { g.beginPath(); g.moveTo(...top); g.lineTo(...axisEnd); g.stroke(); }
  g.restore();
}
