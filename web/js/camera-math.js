// The server's camera, on the CPU: gluLookAt, then gluPerspective or glOrtho
// (the formulas of their manual pages), and the viewport with the image's top
// row first. Used to draw the lights over the image and to orbit the eye.
// Matrices are row-major arrays of rows, applied to column vectors.

export const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const length = (a) => Math.hypot(a[0], a[1], a[2]);
export const normalize = (a) => { const n = length(a); return n > 0 ? scale(a, 1 / n) : [0, 0, 0]; };

function multiply(m, v) {
  return m.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2] + row[3] * v[3]);
}

/** gluLookAt's matrix. */
function lookAt(eye, center, up) {
  const f = normalize(sub(center, eye));
  const s = normalize(cross(f, up));
  const u = cross(s, f);
  return [
    [s[0], s[1], s[2], -dot(s, eye)],
    [u[0], u[1], u[2], -dot(u, eye)],
    [-f[0], -f[1], -f[2], dot(f, eye)],
    [0, 0, 0, 1],
  ];
}

/** gluPerspective's matrix; fovy in degrees. */
function perspective(fovyDeg, aspect, near, far) {
  const f = 1 / Math.tan((fovyDeg * Math.PI) / 360);
  return [
    [f / aspect, 0, 0, 0],
    [0, f, 0, 0],
    [0, 0, (far + near) / (near - far), (2 * far * near) / (near - far)],
    [0, 0, -1, 0],
  ];
}

/** glOrtho's matrix. */
function ortho(left, right, bottom, top, near, far) {
  return [
    [2 / (right - left), 0, 0, -(right + left) / (right - left)],
    [0, 2 / (top - bottom), 0, -(top + bottom) / (top - bottom)],
    [0, 0, -2 / (far - near), -(far + near) / (far - near)],
    [0, 0, 0, 1],
  ];
}

/** The camera with the contract's defaults filled in from `defaults` (schema leaves). */
export function fullCamera(camera = {}, defaults) {
  const out = {};
  for (const [key, value] of Object.entries(defaults)) out[key] = camera[key] ?? value;
  return out;
}

export class View {
  /** @param camera a full camera (fullCamera), width and height of the image in pixels */
  constructor(camera, width, height) {
    this.camera = camera;
    this.width = width;
    this.height = height;
    this.view = lookAt(camera.eye, camera.center, camera.up);
    this.projection = camera.projection === 'ortho'
      ? ortho(camera.left, camera.right, camera.bottom, camera.top, camera.near, camera.far)
      : perspective(camera.fovy, width / height, camera.near, camera.far);
  }

  /** A world point → eye space. */
  toEye(point) { return multiply(this.view, [...point.slice(0, 3), 1]).slice(0, 3); }
  /** A world direction → eye space (the viewing matrix's upper 3×3). */
  directionToEye(d) { return multiply(this.view, [d[0], d[1], d[2], 0]).slice(0, 3); }

  /** An eye-space point → image pixels (top row first), or null behind the eye. */
  project(eyePoint) {
    const clip = multiply(this.projection, [...eyePoint, 1]);
    if (clip[3] <= 1e-9) return null;
    const ndc = [clip[0] / clip[3], clip[1] / clip[3]];
    return [((ndc[0] + 1) / 2) * this.width, ((1 - ndc[1]) / 2) * this.height];
  }
}

/** Rotates v about a unit axis by `angle` radians (Rodrigues). */
function rotate(v, axis, angle) {
  const c = Math.cos(angle), s = Math.sin(angle);
  return add(add(scale(v, c), scale(cross(axis, v), s)), scale(axis, dot(axis, v) * (1 - c)));
}

const kMinPolarRad = (1 * Math.PI) / 180;  // keep the eye off the up axis: gluLookAt degenerates there

/** The eye after orbiting about `center`: yaw about up, pitch about the camera's right axis. */
export function orbit(camera, yawRad, pitchRad) {
  const up = normalize(camera.up);
  let offset = sub(camera.eye, camera.center);
  offset = rotate(offset, up, yawRad);
  const right = normalize(cross(up, offset));
  const polar = Math.acos(Math.max(-1, Math.min(1, dot(normalize(offset), up))));
  const target = Math.max(kMinPolarRad, Math.min(Math.PI - kMinPolarRad, polar - pitchRad));
  if (length(right) > 0) offset = rotate(offset, right, target - polar);  // rotating about up × offset raises the polar angle
  return add(camera.center, offset);
}

/** Moves the eye toward (factor < 1) or away from the centre; ortho extents scale with it. */
export function zoom(camera, factor) {
  const out = { eye: add(camera.center, scale(sub(camera.eye, camera.center), factor)) };
  if (camera.projection === 'ortho')
    for (const key of ['left', 'right', 'bottom', 'top']) out[key] = camera[key] * factor;
  return out;
}
