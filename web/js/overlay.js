// "Show lights": a marker at each light's position and each spotlight's cone,
// drawn on a canvas over the image with the server's own camera math
// (camera-math.js), as the teddy-bear demo's option drew them in GL. Every
// light is labelled; labels stay inside the frame on a dark box (readable
// over a white highlight); a light outside the view is an edge marker
// pointing toward it. The caller passes the scene of the image on screen.
import { View, add, scale, normalize, cross, length, sub } from './camera-math.js';
import { lightKind } from './scene.js';

const kConeSegments = 32;
const kMaxDrawnCutoffDeg = 80;  // a 90° cone is a plane: draw it as a wide cone
const kColors = ['#ffd34d', '#4dd2ff', '#ff6b6b', '#7dff7a', '#d59bff', '#ff9f43', '#ffffff', '#9aa7ff'];
const kEdgeInset = 14;          // CSS pixels between an edge marker and the frame
const kLabelPad = 3;

/**
 * @param canvas the overlay canvas (its pixel size is set here)
 * @param displayed {width, height} of the image on screen (CSS pixels)
 * @param model {camera (full), width, height, lights: [{...full light, index}]}
 * @returns [{index, kind, at, edge, label: {x, y, width, height}}] in CSS pixels (also in canvas.dataset.drawn)
 */
export function drawLights(canvas, displayed, model) {
  const ratio = window.devicePixelRatio || 1;
  canvas.width = Math.round(displayed.width * ratio);
  canvas.height = Math.round(displayed.height * ratio);
  const g = canvas.getContext('2d');
  g.clearRect(0, 0, canvas.width, canvas.height);
  const view = new View(model.camera, model.width, model.height);
  const frame = { width: canvas.width, height: canvas.height, inset: kEdgeInset * ratio, ratio };
  const toCanvas = (p) => (p ? [(p[0] / model.width) * canvas.width, (p[1] / model.height) * canvas.height] : null);
  const project = (eyePoint) => toCanvas(view.project(eyePoint));
  const centerEye = view.toEye(model.camera.center);
  const drawn = [];
  g.lineWidth = 1.5 * ratio;
  g.font = `${12 * ratio}px system-ui, sans-serif`;
  g.textBaseline = 'top';
  for (const light of model.lights) {
    if (!light.enabled) continue;
    const color = kColors[light.index % kColors.length];
    g.strokeStyle = g.fillStyle = color;
    const kind = lightKind(light, light);
    let entry;
    if (kind === 'directional') {
      const direction = normalize(light.space === 'eye' ? light.position.slice(0, 3) : view.directionToEye(light.position));
      entry = directional(g, frame, project, centerEye, direction, `L${light.index} directional`);
    } else {
      const w = light.position[3];
      const point = light.space === 'eye' ? scale(light.position.slice(0, 3), 1 / w) : view.toEye(scale(light.position.slice(0, 3), 1 / w));
      const at = project(point);
      if (at && inside(frame, at)) {
        marker(g, at, ratio);
        entry = { at, edge: false, label: label(g, frame, `L${light.index} ${kind}`, at[0] + 9 * ratio, at[1] - 18 * ratio, color) };
      } else {
        // Behind the eye (no projection): toward its eye-space x and y, the way to turn to see it.
        const target = at ?? [frame.width / 2 + point[0] * 1e4, frame.height / 2 - point[1] * 1e4];
        entry = edgeMarker(g, frame, target, `L${light.index} ${kind} (off view)`, color);
      }
      if (kind === 'spot') cone(g, view, project, point, light, centerEye, ratio);
    }
    drawn.push({ index: light.index, kind, ...entry });
  }
  const css = (v) => Math.round(v / ratio);
  canvas.dataset.drawn = JSON.stringify(drawn.map((d) => ({ index: d.index, kind: d.kind, edge: d.edge, at: d.at?.map(css),
    label: d.label && { x: css(d.label.x), y: css(d.label.y), width: css(d.label.width), height: css(d.label.height) } })));
  return drawn;
}

const inside = (frame, [x, y]) => x >= 0 && y >= 0 && x <= frame.width && y <= frame.height;

/** Where the ray from the frame's centre toward `target` leaves the frame, `inset` inside it. */
function edgePoint(frame, target) {
  const cx = frame.width / 2, cy = frame.height / 2;
  const dx = target[0] - cx, dy = target[1] - cy;
  const hx = cx - frame.inset, hy = cy - frame.inset;
  const t = Math.min(dx !== 0 ? hx / Math.abs(dx) : Infinity, dy !== 0 ? hy / Math.abs(dy) : Infinity);
  if (!Number.isFinite(t)) return { at: [cx, cy], angle: 0 };
  return { at: [cx + dx * t, cy + dy * t], angle: Math.atan2(dy, dx) };
}

function edgeMarker(g, frame, target, text, color) {
  const { at, angle } = edgePoint(frame, target);
  const size = 10 * frame.ratio;
  g.beginPath();
  g.moveTo(at[0] + size * Math.cos(angle), at[1] + size * Math.sin(angle));
  g.lineTo(at[0] + size * Math.cos(angle + 2.4), at[1] + size * Math.sin(angle + 2.4));
  g.lineTo(at[0] + size * Math.cos(angle - 2.4), at[1] + size * Math.sin(angle - 2.4));
  g.closePath();
  g.save();
  g.strokeStyle = '#000';
  g.lineWidth = 3 * frame.ratio;
  g.stroke();
  g.restore();
  g.fill();
  // The label sits on the inner side of the marker.
  const lx = at[0] - Math.cos(angle) * 16 * frame.ratio, ly = at[1] - Math.sin(angle) * 16 * frame.ratio;
  return { at, edge: true, label: label(g, frame, text, lx, ly, color, true) };
}

function directional(g, frame, project, centerEye, direction, text) {
  const to = project(centerEye);
  const reach = Math.max(1, length(centerEye)) * 0.5;
  let from = project(add(centerEye, scale(direction, reach)));
  let edge = false;
  const color = g.fillStyle;
  if (!to) return { at: null, edge: true, label: label(g, frame, text, frame.width / 2, frame.inset, color, true) };
  if (!from || !inside(frame, from) || Math.hypot(from[0] - to[0], from[1] - to[1]) < 4 * frame.ratio) {
    // From behind the eye or beyond the frame: start the arrow at the edge, on the side the light is.
    const screen = [direction[0], -direction[1]];
    if (Math.hypot(...screen) < 1e-6) {
      g.beginPath();
      g.arc(to[0], to[1], 8 * frame.ratio, 0, 2 * Math.PI);
      g.stroke();
      return { at: to, edge: false, label: label(g, frame, `${text} (from behind you)`, to[0] + 10 * frame.ratio, to[1] - 18 * frame.ratio, color) };
    }
    from = edgePoint(frame, [to[0] + screen[0] * 1e4, to[1] + screen[1] * 1e4]).at;
    edge = true;
  }
  arrow(g, from, to, frame.ratio);
  return { at: from, edge, label: label(g, frame, text, from[0] + 6 * frame.ratio, from[1] - 18 * frame.ratio, color, edge) };
}

/** Text on a dark box, moved (not cut) to stay inside the frame. */
function label(g, frame, text, x, y, color, centred = false) {
  const pad = kLabelPad * frame.ratio;
  const width = g.measureText(text).width + 2 * pad;
  const height = 15 * frame.ratio;
  let left = centred ? x - width / 2 : x;
  let top = centred ? y - height / 2 : y;
  left = Math.max(1, Math.min(frame.width - width - 1, left));
  top = Math.max(1, Math.min(frame.height - height - 1, top));
  g.save();
  g.fillStyle = 'rgba(0, 0, 0, 0.7)';
  g.fillRect(left, top, width, height);
  g.fillStyle = color;
  g.fillText(text, left + pad, top + 1.5 * frame.ratio);
  g.restore();
  return { x: left, y: top, width, height };
}

function marker(g, [x, y], ratio) {
  g.save();
  g.strokeStyle = '#000';
  g.lineWidth = 4 * ratio;
  g.beginPath();
  g.arc(x, y, 6 * ratio, 0, 2 * Math.PI);
  g.stroke();
  g.restore();
  g.beginPath();
  g.arc(x, y, 6 * ratio, 0, 2 * Math.PI);
  g.stroke();
  g.beginPath();
  g.arc(x, y, 2 * ratio, 0, 2 * Math.PI);
  g.fill();
}

function arrow(g, from, to, ratio) {
  const angle = Math.atan2(to[1] - from[1], to[0] - from[0]);
  const size = 9 * ratio;
  const path = () => {
    g.beginPath();
    g.moveTo(...from);
    g.lineTo(...to);
  };
  g.save();
  g.strokeStyle = '#000';
  g.lineWidth = 4 * ratio;
  path();
  g.stroke();
  g.restore();
  path();
  g.stroke();
  g.beginPath();
  g.moveTo(...to);
  g.lineTo(to[0] - size * Math.cos(angle - 0.4), to[1] - size * Math.sin(angle - 0.4));
  g.lineTo(to[0] - size * Math.cos(angle + 0.4), to[1] - size * Math.sin(angle + 0.4));
  g.closePath();
  g.fill();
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
