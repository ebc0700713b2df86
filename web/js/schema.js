// The scene's JSON Schema, read from the server's /openapi.json (generated
// there from the validator's own field tables), flattened into the leaf
// descriptions the controls need: type, legal range, enum, default, GL name.
// Nothing here states a range of its own, so the sliders cannot drift from
// what the server accepts.

/** @typedef {{
 *   name: string, kind: string, glName: string, description: string,
 *   min?: number, max?: number, minExclusive?: boolean, maxExclusive?: boolean,
 *   alsoAllowed?: number[], enum?: any[], default?: any, length?: number,
 *   itemKind?: string
 * }} Leaf */

export class SceneSchema {
  /** @param {object} scene the Scene schema (components.schemas.Scene) */
  constructor(scene) {
    this.root = scene;
    this.defs = scene.$defs ?? {};
    const branches = this.defs.object?.oneOf ?? [];
    this.branches = new Map(branches.map((b) => [b.properties.shape.const, b]));
    // Keys present in every shape branch are the object's own; the rest are shape parameters.
    const keySets = branches.map((b) => Object.keys(b.properties));
    this.objectKeys = keySets.length ? keySets.reduce((a, k) => a.filter((x) => k.includes(x))) : [];
  }

  static async load(fetchImpl = fetch) {
    const response = await fetchImpl('/openapi.json');
    if (!response.ok) throw new Error(`GET /openapi.json: ${response.status}`);
    const document = await response.json();
    return new SceneSchema(document.components.schemas.Scene);
  }

  resolve(node) {
    let seen = 0;
    while (node && node.$ref && seen++ < 16) {
      const target = this.defs[node.$ref.replace('#/$defs/', '')];
      const { $ref, ...siblings } = node;
      node = { ...target, ...siblings };  // 2020-12: siblings of $ref annotate it
    }
    return node;
  }

  properties(defName) { return this.resolve({ $ref: `#/$defs/${defName}` }).properties ?? {}; }
  sceneLeaf(name) { return this.leaf(name, this.root.properties[name]); }
  cameraLeaf(name) { return this.leaf(name, this.properties('camera')[name]); }
  lightModelLeaf(name) { return this.leaf(name, this.properties('lightModel')[name]); }
  lightLeaf(index, name) { return this.leaf(name, this.properties(index === 0 ? 'light0' : 'light')[name]); }
  materialLeaf(name) { return this.leaf(name, this.properties('material')[name]); }
  maxLights() { return this.root.properties.lights?.maxItems ?? 0; }
  shapes() { return [...this.branches.keys()]; }
  shapeDescription(shape) { return this.branches.get(shape)?.description ?? ''; }
  shapeParameters(shape) {
    const branch = this.branches.get(shape);
    if (!branch) return [];
    return Object.keys(branch.properties).filter((k) => !this.objectKeys.includes(k))
      .map((k) => this.leaf(k, branch.properties[k]));
  }
  objectLeaf(shape, name) {
    const branch = this.branches.get(shape) ?? [...this.branches.values()][0];
    return this.leaf(name, branch?.properties[name]);
  }
  /** The classic OpenGL materials' names ($defs.classicMaterial), usable where /materials lacks them. */
  classicMaterials() { return this.defs.classicMaterial?.enum ?? []; }
  /** A classic material's values ({ambient, diffuse, specular, emission, shininess}), or undefined. */
  classicMaterial(name) { return this.defs.classicMaterial?.['x-materials']?.[name]; }
  requiredShapeKeys(shape) { return (this.branches.get(shape)?.required ?? []).filter((k) => k !== 'shape'); }

  /** {key: default} of a $defs entry ('camera', 'material', …); a key with no default is left out. */
  defaults(defName) {
    const out = {};
    for (const [key, raw] of Object.entries(this.properties(defName))) {
      const leaf = this.leaf(key, raw);
      if ('default' in leaf) out[key] = leaf.default;
    }
    return out;
  }
  /** Defaults of light i: GL_LIGHT0's differ from GL_LIGHT1–7's. */
  lightDefaults(index) { return this.defaults(index === 0 ? 'light0' : 'light'); }

  /** The transform steps: [{name, glName, description, length, uniform}] */
  transformSteps() {
    return (this.resolve(this.defs.transformStep)?.oneOf ?? []).map((step) => {
      const name = Object.keys(step.properties)[0];
      const value = step.properties[name];
      const vector = value.oneOf ? value.oneOf.find((v) => v.type === 'array') : value;
      return { name, glName: value['x-glName'] ?? '', description: value.description ?? '',
        length: vector.maxItems, uniform: Boolean(value.oneOf?.some((v) => v.type === 'number')) };
    });
  }

  /** @returns {Leaf} */
  leaf(name, raw) {
    const node = this.resolve(raw) ?? {};
    const leaf = { name, kind: 'unknown', glName: node['x-glName'] ?? '', description: node.description ?? '' };
    if ('default' in node) leaf.default = node.default;
    // A colour's channel bounds, if the contract sets any, are its array form's item bounds.
    if (raw && raw.$ref === '#/$defs/color')
      return { ...leaf, ...bounds(this.defs.color?.oneOf?.find((b) => b.type === 'array')?.items), kind: 'color' };
    if (node.anyOf) {
      const range = node.anyOf.find((b) => b.type);
      Object.assign(leaf, bounds(range), { kind: range.type });
      leaf.alsoAllowed = node.anyOf.filter((b) => 'const' in b).map((b) => b.const);
      return leaf;
    }
    if (node.enum) return { ...leaf, ...bounds(node), kind: node.type === 'string' ? 'enum' : node.type, enum: node.enum };
    if (node.type === 'array') {
      const items = node.items ?? {};
      if (node.minItems !== undefined && node.minItems === node.maxItems)
        return { ...leaf, ...bounds(items), kind: 'vector', length: node.maxItems, itemKind: items.type };
      return { ...leaf, ...bounds(items), kind: 'list', itemKind: items.type };
    }
    if (node.oneOf) return { ...leaf, kind: 'reference' };  // a material or its name
    if (node.type) leaf.kind = node.type;
    return { ...leaf, ...bounds(node) };
  }
}

function bounds(node = {}) {
  const out = {};
  if ('minimum' in node) out.min = node.minimum;
  if ('exclusiveMinimum' in node) { out.min = node.exclusiveMinimum; out.minExclusive = true; }
  if ('maximum' in node) out.max = node.maximum;
  if ('exclusiveMaximum' in node) { out.max = node.exclusiveMaximum; out.maxExclusive = true; }
  return out;
}

/** "[0, 90] or 180", "(0, 180)", "≥ 0", "any number": the legal range in words. */
export function rangeText(leaf) {
  const hasMin = leaf.min !== undefined, hasMax = leaf.max !== undefined;
  let text;
  if (leaf.enum && leaf.kind !== 'enum') text = leaf.enum.join(', ');
  else if (hasMin && hasMax)
    text = `${leaf.minExclusive ? '(' : '['}${leaf.min}, ${leaf.max}${leaf.maxExclusive ? ')' : ']'}`;
  else if (hasMin) text = `${leaf.minExclusive ? '>' : '≥'} ${leaf.min}`;
  else if (hasMax) text = `${leaf.maxExclusive ? '<' : '≤'} ${leaf.max}`;
  else text = leaf.itemKind === 'integer' || leaf.kind === 'integer' ? 'any integer' : 'any number';
  if (leaf.alsoAllowed?.length) text += ` or ${leaf.alsoAllowed.join(', ')}`;
  return text;
}
