// The mistakes students make in envMapping.html (handout, section 4: the view vector reflected
// about the normal, in view space, looked up in the cube map). No edit here touches the
// cube-map lookup line itself: the layer decides which lookup is right (the cube-map loader), and a
// mistake stated on the reflection vector stays a mistake whichever it is. `catches`: as in
// the catalogue.

export const ENV_MAPPING_MISTAKES = [
  {
    id: 'env-v-reversed',
    page: 'envMapping.html',
    kind: 'sign',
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
    kind: 'mirror',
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
    kind: 'per-vertex',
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
      // The fragment shader's reflect(v, n) then returns vReflect (reflect(I, 0) = I), so a mistake
      // made on r (the mirror) still composes with this one.
      ['vec3 v = normalize(vPosition);', 'vec3 v = vReflect;'],
      [
        `vec3 n = normalLength2 > 1e-12 ? vNormal * inversesqrt(normalLength2)
                                 : normalize(cross(dFdx(vPosition), dFdy(vPosition)));`,
        'vec3 n = vec3(0.0);',
      ],
    ],
  },
  {
    id: 'env-reflect-swapped',
    page: 'envMapping.html',
    kind: 'arguments',
    name: { es: 'argumentos de reflect() intercambiados', en: "reflect()'s arguments swapped" },
    what: {
      es: 'reflect(I, N) refleja el vector incidente I respecto de la normal N: reflect(v, n), en ese orden.',
      en: 'reflect(I, N) reflects the incident vector I about the normal N: reflect(v, n), in that order.',
    },
    edits: [['vec3 r = reflect(v, n);', 'vec3 r = reflect(n, v);']],
  },
  {
    id: 'env-output-alpha-zero',
    page: 'envMapping.html',
    kind: 'factor',
    name: { es: 'alfa de salida 0', en: 'output alpha 0' },
    what: {
      es: 'gl_FragColor debe tener alfa 1: con alfa 0 el lienzo es transparente y no se ve el color calculado (se lee negro).',
      en: 'gl_FragColor must have alpha 1: with alpha 0 the canvas is transparent and the colour computed is not seen (it reads back black).',
    },
    edits: [['gl_FragColor = vec4(color, 1.0);', 'gl_FragColor = vec4(color, 0.0);']],
  },
  {
    id: 'env-world-space',
    page: 'envMapping.html',
    kind: 'space',
    name: { es: 'reflexión en espacio del mundo', en: 'reflection in world space' },
    what: {
      es: 'El mapa de entorno está fijo a la cámara: refleja en espacio de la cámara (modelViewMatrix, normalMatrix), no del mundo.',
      en: 'The environment is fixed to the camera: reflect in view space (modelViewMatrix, normalMatrix), not in world space.',
    },
    edits: [
      ['vPosition = viewPosition.xyz;', 'vPosition = (modelMatrix * vec4(position, 1.0)).xyz;'],
      ['vNormal = normalMatrix * normal;', 'vNormal = mat3(modelMatrix) * normal;'],
      ['vec3 v = normalize(vPosition);', 'vec3 v = normalize(vPosition - cameraPosition);'],
    ],
  },
];
