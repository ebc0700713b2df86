// What a preset shows and what to try with it, shown beside the image (not
// only as a tooltip: touch screens never show one). The description is the
// server's (/v1/presets); a preset's own "try" lines, when it has them, come
// first. Otherwise the page suggests the lecture's experiments ("try moving
// the light around…") for the presets it knows, naming the controls to use.
import { h } from './widgets.js';

const kTry = {
  'sphere': ['Try moving the light: drag GL_LIGHT0\'s position x and y; set w to 0 to make it a distant light.',
    'Try different shininesses (1 to 128) and watch the highlight shrink.'],
  'light-types': ['Turn on "Show lights" and move each light with its position sliders.',
    'Try switching a light\'s type (directional, point, spot) and its colours.'],
  'material-study': ['Try changing one sphere\'s specular colour or shininess and compare it with its neighbours.'],
  'attenuation': ['Try setting linearAttenuation and quadraticAttenuation to 0: every sphere is then as bright.'],
  'jewel-and-ball': ['Try the jewel\'s shade model (object 0, smooth) or more slices and stacks while it stays flat.'],
  'overdriven-lights': ['Try turning lights off (enabled) one by one, or lowering the global ambient, until the colour comes back.'],
  'spotlight-square': ['Try moving the left spotlight\'s position x: the 1×1 square stays black until the cone covers a vertex.'],
  'teddy-bear': ['Drag the image to look at the bear from different angles: the fur looks the same, the eyes\' highlight moves.',
    'Try making the fur shiny: give "fur" a specular grey and a higher shininess.'],
  'two-sided-square': ['Try turning twoSide off in the light model and compare the turned square.'],
  'viewer-infinite': ['Try turning localViewer on in the light model and watch the highlight move (or load "Local viewer").'],
  'viewer-local': ['Try turning localViewer off and watch the highlight slide (or load "Infinite viewer").'],
};

/** The lines to try for a preset: its own, else none when its description already says what to try, else the page's. */
export function tryLines(preset) {
  if (Array.isArray(preset.try)) return preset.try;
  if (typeof preset.try === 'string') return [preset.try];
  if (/\btry\b/i.test(preset.description ?? '')) return [];
  return kTry[preset.name] ?? [];
}

/** Fills `root` with the preset's title, description and what to try; `edited` adds that the scene has changed since. */
export function showPresetInfo(root, preset, edited) {
  if (!preset) { root.hidden = true; root.replaceChildren(); return; }
  const lines = tryLines(preset);
  root.hidden = false;
  root.dataset.preset = preset.name;
  root.replaceChildren(...[
    h('h2', {}, preset.title || preset.name),
    preset.description ? h('p.description', {}, preset.description) : null,
    lines.length ? h('ul.try', { 'aria-label': 'What to try' }, ...lines.map((line) => h('li', {}, line))) : null,
    edited ? h('p.edited', {}, `Edited since the preset was loaded: click "${preset.title || preset.name}" to start again.`) : null,
  ].filter(Boolean));
}
