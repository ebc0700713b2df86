// The scene being edited: the exact JSON object that is sent to the server.
// Controls read and write it by JSON Pointer (RFC 6901); fields the user has
// not touched stay absent, so the scene states only what it needs.

export function parsePointer(pointer) {
  if (pointer === '') return [];
  return pointer.slice(1).split('/').map((part) => part.replace(/~1/g, '/').replace(/~0/g, '~'));
}

export function joinPointer(parts) {
  return parts.map((p) => '/' + String(p).replace(/~/g, '~0').replace(/\//g, '~1')).join('');
}

export function getAt(root, pointer) {
  let node = root;
  for (const part of parsePointer(pointer)) {
    if (node === null || typeof node !== 'object') return undefined;
    node = node[part];
  }
  return node;
}

/** Sets the value, creating containers on the way: an array where the next key is an index. */
export function setAt(root, pointer, value) {
  const parts = parsePointer(pointer);
  let node = root;
  parts.slice(0, -1).forEach((part, i) => {
    if (node[part] === undefined || node[part] === null || typeof node[part] !== 'object')
      node[part] = /^\d+$/.test(parts[i + 1]) ? [] : {};
    node = node[part];
  });
  node[parts[parts.length - 1]] = value;
}

export function removeAt(root, pointer) {
  const parts = parsePointer(pointer);
  const parent = getAt(root, joinPointer(parts.slice(0, -1)));
  if (parent && typeof parent === 'object') {
    const key = parts[parts.length - 1];
    if (Array.isArray(parent)) parent.splice(Number(key), 1);
    else delete parent[key];
  }
}

/** A contract colour (gray number, [r,g,b], [r,g,b,a]) as [r,g,b,a]. */
export function toRgba(color, fallback = [0, 0, 0, 1]) {
  if (typeof color === 'number') return [color, color, color, 1];
  if (Array.isArray(color) && color.length === 3) return [...color, 1];
  if (Array.isArray(color) && color.length === 4) return [...color];
  return toRgba(fallback, [0, 0, 0, 1]);
}

/** The shortest contract form of [r,g,b,a]: [r,g,b] when alpha is 1. */
export function fromRgba(rgba) {
  return rgba[3] === 1 ? rgba.slice(0, 3) : rgba.slice();
}

export function grayOf(color, fallback = 0) {
  if (color === undefined) return fallback;
  const [r, g, b] = toRgba(color);
  return (r + g + b) / 3;
}

export const clone = (value) => (value === undefined ? undefined : JSON.parse(JSON.stringify(value)));

/** Rounds for display and for values the page computes (orbit), not for typed ones. */
export function tidy(x, digits = 4) {
  const scale = 10 ** digits;
  const rounded = Math.round(x * scale) / scale;
  return Object.is(rounded, -0) ? 0 : rounded;
}

/** Which of GL's three light kinds a light is: directional (w = 0), spot (cutoff ≠ 180), point. */
export function lightKind(light, defaults) {
  const position = light.position ?? defaults.position;
  if (position[3] === 0) return 'directional';
  const cutoff = light.spotCutoff ?? defaults.spotCutoff;
  return cutoff === 180 ? 'point' : 'spot';
}

/** JSON with two-space indents, arrays of numbers and strings kept on one line. */
export function prettyJson(value, indent = '') {
  if (Array.isArray(value)) {
    if (value.every((v) => v === null || typeof v !== 'object')) return `[${value.map((v) => JSON.stringify(v)).join(', ')}]`;
    if (value.length === 0) return '[]';
    const inner = indent + '  ';
    return `[\n${value.map((v) => inner + prettyJson(v, inner)).join(',\n')}\n${indent}]`;
  }
  if (value !== null && typeof value === 'object') {
    const keys = Object.keys(value).filter((k) => value[k] !== undefined);
    if (keys.length === 0) return '{}';
    const inner = indent + '  ';
    return `{\n${keys.map((k) => `${inner}${JSON.stringify(k)}: ${prettyJson(value[k], inner)}`).join(',\n')}\n${indent}}`;
  }
  return JSON.stringify(value);
}
