// One-line notes where GL's rules surprise, read from the scene alone:
// {pointer, text, surprise}. A surprise is also listed under the image; a
// plain note only sits beside its control. The teapot's winding: the note
// points to the object's frontFace ("cw" is GL's glFrontFace(GL_CW)).
import { joinPointer } from './scene.js';

// GLUT's teapot is wound clockwise (glutSolidTeapot's patches), its other
// solids counter-clockwise: with GL_CCW front faces its outside is a back face.
const kClockwiseShapes = ['teapot'];

const positionNote = (w) => (w === 0
  ? 'w = 0: a directional light; (x, y, z) is the direction it shines from, as if infinitely far (no attenuation, no spot).'
  : `w = ${w}: a point light at (x/w, y/w, z/w); w = 0 would make it directional.`);

/**
 * @param scene the scene as edited
 * @param lightDefaults (index) => that light's defaults (schema.lightDefaults)
 * @param materialDefaults the material's defaults (schema.defaults('material'))
 */
export function glHints(scene, lightDefaults, materialDefaults) {
  const hints = [];
  if (scene.lighting === false)
    hints.push({ pointer: '/lighting', text: 'Lighting off (glDisable(GL_LIGHTING)): each object is drawn in one colour, its front '
      + 'material\'s diffuse, as glColor would set it: no lights, no ambient, no emission, the same on both sides.' });
  const lights = Array.isArray(scene.lights) ? scene.lights : [{}];
  lights.forEach((light, i) => {
    const defaults = lightDefaults(i);
    const position = light?.position ?? defaults.position;
    if (Array.isArray(position) && position.length === 4)
      hints.push({ pointer: `/lights/${i}/position`, text: positionNote(position[3]) });
    if (light?.spotCutoff === 180 && Array.isArray(position) && position[3] !== 0)
      hints.push({ pointer: `/lights/${i}/spotCutoff`, surprise: light.spotDirection !== undefined || light.spotExponent !== undefined,
        text: 'spotCutoff 180 is GL\'s "no spot": this light shines every way, a point light; spotDirection and spotExponent do nothing.' });
  });
  const twoSide = scene.lightModel?.twoSide === true;
  (Array.isArray(scene.objects) ? scene.objects : []).forEach((object, i) => {
    if (!object || typeof object !== 'object') return;
    if (twoSide && kClockwiseShapes.includes(object.shape) && object.frontFace !== 'cw')
      hints.push({ pointer: `/objects/${i}`, surprise: true,
        text: `GLUT's ${object.shape} is wound clockwise, so with twoSide its outside is lit with the back material `
          + '(the front one when there is no backMaterial) and the normal reversed: dark, with colour only at the rim. '
          + 'GL\'s answer is glFrontFace(GL_CW): set this object\'s frontFace to "cw".' });
    materialHints(scene, object.material, `/objects/${i}/material`, materialDefaults, hints);
    if (object.backMaterial !== undefined) materialHints(scene, object.backMaterial, `/objects/${i}/backMaterial`, materialDefaults, hints);
  });
  for (const [name, material] of Object.entries(scene.materials ?? {}))
    materialHints(scene, material, joinPointer(['materials', name]), materialDefaults, hints);
  return hints;
}

function materialHints(scene, material, pointer, defaults, hints) {
  if (!material || typeof material !== 'object') return;  // a name: its own entry is checked
  const shininess = material.shininess ?? defaults.shininess;
  const specular = material.specular ?? defaults.specular;
  const black = specular === 0 || (Array.isArray(specular) && specular.slice(0, 3).every((c) => c === 0));
  if (shininess === 0 && !black)
    hints.push({ pointer: `${pointer}/shininess`, surprise: material.shininess === 0,
      text: 'shininess 0: (n·h)^0 = 1, so the full specular colour is added wherever the light reaches, not a highlight.' });
}
