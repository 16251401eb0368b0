// The mistakes students make in envMapping.html (handout, section 4: the view vector reflected
// about the normal, in view space, looked up in the cube map). No edit here touches the
// cube-map lookup line itself: the layer decides which lookup is right (js/assets.js), and a
// mistake stated on the reflection vector stays a mistake whichever it is. `catches`: as in
// course/mistakes/phong.js.

export const ENV_MAPPING_MISTAKES = [
  {
    id: 'env-v-reversed',
    page: 'envMapping.html',
    inspect: { inspect: 'vPosition' },
    catches: ['default', 'above'],
    name: { es: 'v del punto a la cámara', en: 'v from the point to the camera' },
    what: {
      es: 'reflect() espera el vector incidente, de la cámara al punto (en espacio de la cámara, la posición misma), no del punto a la cámara.',
      en: 'reflect() wants the incident vector, from the camera to the point (in view space, the position itself), not from the point to the camera.',
    },
    edits: [['vec3 v = normalize(vPosition);', 'vec3 v = normalize(-vPosition);']],
  },
  {
    id: 'env-not-mirrored',
    page: 'envMapping.html',
    catches: ['default', 'above'],
    name: { es: 'mapa de entorno con x invertida', en: 'environment looked up with x mirrored' },
    what: {
      es: 'El entorno se ve reflejado de izquierda a derecha: la componente x de la dirección con la que se consulta el cube map tiene el signo cambiado.',
      en: 'The environment appears flipped left to right: the x component of the direction the cube map is looked up with has the wrong sign.',
    },
    edits: [['vec3 r = reflect(v, n);', 'vec3 r = reflect(v, n) * vec3(-1.0, 1.0, 1.0);']],
  },
  {
    id: 'env-reflection-per-vertex',
    page: 'envMapping.html',
    catches: ['teapot-close'],
    name: { es: 'reflexión calculada por vértice', en: 'reflection computed per vertex' },
    what: {
      es: 'El vector reflejado se calcula en el vertex shader y se interpola: en mallas con pocos polígonos se ven las caras. Calcúlalo en el fragment shader.',
      en: 'The reflected vector is computed in the vertex shader and interpolated, so few-polygon meshes show their faces: compute it in the fragment shader.',
    },
    edits: [
      ['varying vec3 vPosition;', 'varying vec3 vPosition;\nvarying vec3 vReflect;'],
      [
        'vNormal = normalMatrix * normal;',
        'vNormal = normalMatrix * normal;\n  vReflect = reflect(normalize(viewPosition.xyz), normalize(vNormal));',
      ],
      ['vec3 r = reflect(v, n);', 'vec3 r = vReflect;'],
    ],
  },
  {
    id: 'env-normal-not-renormalised',
    page: 'envMapping.html',
    inspect: { inspect: 'vNormal', inspectAs: 'length' },
    catches: ['teapot-close'],
    name: { es: 'normal sin renormalizar antes de reflect()', en: 'normal not renormalised before reflect()' },
    what: {
      es: 'reflect() supone una normal unitaria y la interpolada no lo es: normalízala en el fragment shader antes de reflejar.',
      en: 'reflect() assumes a unit normal and the interpolated one is not: normalise it in the fragment shader before reflecting.',
    },
    edits: [['vec3 r = reflect(v, n);', 'vec3 r = reflect(v, vNormal);']],
  },
  {
    id: 'env-no-normal-matrix',
    page: 'envMapping.html',
    inspect: { inspect: 'vNormal' },
    catches: ['above', 'below-behind'],
    name: { es: 'normal sin normalMatrix', en: 'normal not transformed by normalMatrix' },
    what: {
      es: 'La normal se pasa en espacio del objeto; en el vertex shader hay que llevarla a espacio de la cámara con normalMatrix.',
      en: 'The normal is passed in object space; the vertex shader must bring it to view space with normalMatrix.',
    },
    edits: [['vNormal = normalMatrix * normal;', 'vNormal = normal;']],
  },
];
